#ifndef ANTENNA_SIM_APPENDIX_CHECKS_H_
#define ANTENNA_SIM_APPENDIX_CHECKS_H_

// The report's appendices B and C on a simulated maneuver: the Shuttle's
// rotation and the mast-base moment (B), the accelerometer transform (C).

#include <vector>

#include "model/antenna_model.h"
#include "model/mast_sensors.h"
#include "sim/simulation.h"

namespace antenna {

/// Appendix B: the base torque -lambda1 th1^ sin(omega t) on a Shuttle of
/// inertia I_s turns it by th_s^ = lambda1 th1^ / (I_s omega^2), omega = 2 pi / T.
double ShuttleRotationAmplitude(double base_stiffness_Nm_per_rad, double theta1_amplitude_rad, double period_s,
                                double shuttle_inertia_kgm2);

/// A signal's oscillation after t0: the largest |x| and the mean interval
/// between its upward zero crossings (period 0 with fewer than two).
struct Oscillation {
  double amplitude = 0.0;
  double period_s = 0.0;
  int upward_crossings = 0;
};
Oscillation OscillationAfter(const std::vector<double>& t, const std::vector<double>& x, double t0);

/// Appendix C on a trajectory of the model: the sensor accelerations from
/// the exact planar kinematics of the two-link mast, x(z) = L1 sin th1 +
/// (z - L1) sin th2 for z > L1 (vertical motion neglected, as the report
/// does), with th'' from the equations of motion; th1'', th2'' back from the
/// linear transform. The difference is the small-angle approximation.
struct AccelerometerCheck {
  double max_theta1dd_rad_s2 = 0.0, max_theta2dd_rad_s2 = 0.0;  ///< max |th''| over the run
  double max_theta1dd_error_rad_s2 = 0.0, max_theta2dd_error_rad_s2 = 0.0;  ///< max |reconstructed - th''|
};
AccelerometerCheck CheckAccelerometers(const AntennaModel& model, const SimulationResult& simulation,
                                       const MastSensorGeometry& sensors, double gimbal_rest_rad);

}  // namespace antenna

#endif  // ANTENNA_SIM_APPENDIX_CHECKS_H_
