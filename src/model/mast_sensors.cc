#include "model/mast_sensors.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

namespace antenna {

bool MastSensorGeometry::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(link1_length_m > 0.0 && link2_length_m > 0.0 && std::isfinite(link1_length_m) &&
        std::isfinite(link2_length_m)))
    return fail("sensors: L1 and L2 must be positive");
  const double length = link1_length_m + link2_length_m;
  if (!(crossover_m > 0.0 && crossover_m <= length)) return fail("sensors: the crossover point must lie on the mast");
  if (std::abs(crossover_m - link1_length_m) < 1e-6 * length)
    return fail("sensors: the crossover point is the link joint: th1 and th2 cannot be told apart");
  return true;
}

Eigen::Matrix2d MastSensorTransform(const MastSensorGeometry& g) {
  std::string error;
  if (!g.IsValid(&error)) throw std::invalid_argument(error);
  Eigen::Matrix2d t;
  t << g.link1_length_m, g.link2_length_m, g.link1_length_m, g.crossover_m - g.link1_length_m;
  return t;
}

Eigen::Vector2d MastAnglesFromDisplacements(const MastSensorGeometry& g, double x_top, double x_cross) {
  return MastSensorTransform(g).partialPivLu().solve(Eigen::Vector2d(x_top, x_cross));
}

}  // namespace antenna
