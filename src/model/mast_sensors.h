#ifndef ANTENNA_MODEL_MAST_SENSORS_H_
#define ANTENNA_MODEL_MAST_SENSORS_H_

// Appendix C: the feedback signals th1, th2 of the 4-DOF mast from two
// accelerometers, at the mast top and at the crossover point kL of the
// second mode (section 2.2), where the real mast and the model agree.

#include <string>

#include <Eigen/Core>

namespace antenna {

/// Where the sensors sit and what the 4-DOF model calls L1 and L2.
struct MastSensorGeometry {
  double link1_length_m = 0.0;  ///< L1 of the 4-DOF variant
  double link2_length_m = 0.0;  ///< L2
  double crossover_m = 0.0;     ///< kL: the second mode's crossover (section 2.2)
  bool IsValid(std::string* error) const;
};

/// Solves [[L1, L2], [L1, kL - L1]] (th1, th2) = (x_top, x_kL) (appendix
/// C): the mast angles from the lateral motion at the top and at the
/// crossover point (the same transform holds for displacements, rates and
/// accelerations). Throws std::invalid_argument if the geometry fails IsValid
/// (kL = L1 makes the transform singular).
Eigen::Vector2d MastAnglesFromDisplacements(const MastSensorGeometry& geometry, double x_top_m,
                                            double x_crossover_m);

/// The transform's matrix [[L1, L2], [L1, kL - L1]].
Eigen::Matrix2d MastSensorTransform(const MastSensorGeometry& geometry);

}  // namespace antenna

#endif  // ANTENNA_MODEL_MAST_SENSORS_H_
