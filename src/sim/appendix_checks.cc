#include "sim/appendix_checks.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dynamics/lagrange.h"

namespace antenna {

double ShuttleRotationAmplitude(double lambda1, double theta1, double period_s, double inertia) {
  if (!(period_s > 0.0 && inertia > 0.0)) throw std::invalid_argument("appendix B: period and inertia must be positive");
  const double omega = 2.0 * std::numbers::pi / period_s;
  return lambda1 * theta1 / (inertia * omega * omega);
}

Oscillation OscillationAfter(const std::vector<double>& t, const std::vector<double>& x, double t0) {
  if (t.size() != x.size()) throw std::invalid_argument("oscillation: t and x differ in length");
  Oscillation o;
  double first = 0.0, last = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] <= t0) continue;
    o.amplitude = std::max(o.amplitude, std::abs(x[i]));
    if (i > 0 && t[i - 1] > t0 && x[i - 1] < 0.0 && x[i] >= 0.0) {
      const double tc = t[i - 1] + (t[i] - t[i - 1]) * (-x[i - 1]) / (x[i] - x[i - 1]);
      if (o.upward_crossings == 0) first = tc;
      last = tc;
      ++o.upward_crossings;
    }
  }
  if (o.upward_crossings >= 2) o.period_s = (last - first) / (o.upward_crossings - 1);
  return o;
}

AccelerometerCheck CheckAccelerometers(const AntennaModel& model, const SimulationResult& sim,
                                       const MastSensorGeometry& g, double gimbal_rest_rad) {
  const IntegrationResult& traj = sim.integration;
  AccelerometerCheck c;
  const double l1 = g.link1_length_m, l2 = g.link2_length_m, lk = g.crossover_m - g.link1_length_m;
  for (size_t i = 0; i < traj.t.size(); ++i) {
    const State& x = traj.x[i];
    const Eigen::Vector4d q(x[0], x[1], x[2], x[3]), qd(x[4], x[5], x[6], x[7]);
    const Eigen::Vector4d qdd = Accelerations(model, q, qd, sim.torque_Nm[i], gimbal_rest_rad);
    // d^2/dt^2 (L sin th) = L (cos th th'' - sin th th'^2).
    auto link = [](double len, double th, double thd, double thdd) {
      return len * (std::cos(th) * thdd - std::sin(th) * thd * thd);
    };
    const double a_top = link(l1, q(0), qd(0), qdd(0)) + link(l2, q(1), qd(1), qdd(1));
    const double a_cross = link(l1, q(0), qd(0), qdd(0)) + link(lk, q(1), qd(1), qdd(1));
    const Eigen::Vector2d back = MastAnglesFromDisplacements(g, a_top, a_cross);
    c.max_theta1dd_rad_s2 = std::max(c.max_theta1dd_rad_s2, std::abs(qdd(0)));
    c.max_theta2dd_rad_s2 = std::max(c.max_theta2dd_rad_s2, std::abs(qdd(1)));
    c.max_theta1dd_error_rad_s2 = std::max(c.max_theta1dd_error_rad_s2, std::abs(back(0) - qdd(0)));
    c.max_theta2dd_error_rad_s2 = std::max(c.max_theta2dd_error_rad_s2, std::abs(back(1) - qdd(1)));
  }
  return c;
}

}  // namespace antenna
