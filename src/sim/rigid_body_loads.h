#ifndef ANTENNA_SIM_RIGID_BODY_LOADS_H_
#define ANTENNA_SIM_RIGID_BODY_LOADS_H_

// Gimbal forces of the rigid antenna and the static mast displacements they
// cause (program G_FORCES, eqs. 3.48-3.61): verification A of section 3.6.

#include "model/antenna_model.h"
#include "sim/torque_profile.h"

namespace antenna {

struct GimbalLoads {
  double fx_N = 0.0;            ///< horizontal gimbal force (3.51)
  double fy_N = 0.0;            ///< vertical gimbal force (3.51)
  double moment_Nm = 0.0;       ///< reaction torque on the mast, -u (3.54)
  double base_moment_Nm = 0.0;  ///< M1 at lambda1 (3.55)
  double joint_moment_Nm = 0.0; ///< M2 at lambda2 (3.56)
  double theta1_static_rad = 0.0;  ///< M1 / lambda1 (3.57)
  double theta2_static_rad = 0.0;  ///< M1 / lambda1 + M2 / lambda2 (3.58)
  double theta4_static_rad = 0.0;  ///< (3.59)-(3.61)
};

/// Loads at time t of the rigid maneuver `profile` (alpha from RigidPitchAt).
/// F_z = alpha'^2 S (centrifugal, 3.49), F_R = alpha'' S (transversal, 3.50),
/// S = L23 M3 + (L23 + Ls1) M4; F_x = F_z cos(alpha) + F_R sin(alpha),
/// F_y = F_z sin(alpha) - F_R cos(alpha). The mast lengths are L1 = RL/(R+1),
/// L2 = L/(R+1), as G_FORCES has them.
GimbalLoads RigidBodyGimbalLoads(const AntennaModel& model, const TorqueProfile& profile, double t);

}  // namespace antenna

#endif  // ANTENNA_SIM_RIGID_BODY_LOADS_H_
