#include "sim/rigid_body_loads.h"

#include <cmath>

namespace antenna {

GimbalLoads RigidBodyGimbalLoads(const AntennaModel& model, const TorqueProfile& profile,
                                 double t) {
  const SystemParameters& p = model.parameters();
  const double inertia = model.RigidAntennaInertia();
  const RigidPitch pitch = RigidPitchAt(profile, inertia, t);
  const double u = profile.TorqueAt(t);
  const double accel = u / inertia;
  const double l23 = p.antenna.boom_length_m, ls1 = p.antenna.dish_arm_length_m;
  const double s = l23 * p.antenna.boom_mass_kg + (l23 + ls1) * p.antenna.dish_mass_kg;
  const double fz = pitch.rate_rad_s * pitch.rate_rad_s * s;  // (3.49)
  const double fr = accel * s;                                  // (3.50)
  GimbalLoads g;
  g.fx_N = fz * std::cos(pitch.angle_rad) + fr * std::sin(pitch.angle_rad);
  g.fy_N = fz * std::sin(pitch.angle_rad) - fr * std::cos(pitch.angle_rad);
  g.moment_Nm = -u;
  const double r = p.mast.length_ratio, l = p.mast.length_m;
  const double l1 = r * l / (r + 1), l2 = l / (r + 1), l0 = p.mast.tip_offset_m;
  g.base_moment_Nm = -g.fx_N * (l1 + l2) + g.fy_N * l0 + g.moment_Nm;  // (3.55)
  g.joint_moment_Nm = -g.fx_N * l2 + g.fy_N * l0 + g.moment_Nm;        // (3.56)
  g.theta1_static_rad = g.base_moment_Nm / p.mast.base_stiffness_Nm_per_rad;
  g.theta2_static_rad = g.theta1_static_rad + g.joint_moment_Nm / p.mast.joint_stiffness_Nm_per_rad;
  // (3.60): the dish's inertia force M4 alpha'' (L23 + Ls1) on the arm Ls1.
  g.theta4_static_rad =
      -accel * (l23 + ls1) * p.antenna.dish_mass_kg * ls1 / p.antenna.dish_stiffness_Nm_per_rad;
  return g;
}

}  // namespace antenna
