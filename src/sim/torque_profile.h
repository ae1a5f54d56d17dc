#ifndef ANTENNA_SIM_TORQUE_PROFILE_H_
#define ANTENNA_SIM_TORQUE_PROFILE_H_

// Piecewise-constant gimbal-motor torque histories (section 3.5).

#include <string>
#include <vector>

namespace antenna {

/// torques_Nm[i] acts on [switch_times_s[i], switch_times_s[i+1]); before the
/// first and after the last switch time the torque is zero. The switch times
/// are the integration breakpoints.
struct TorqueProfile {
  std::vector<double> switch_times_s;  ///< n + 1 strictly increasing times
  std::vector<double> torques_Nm;      ///< n torques

  double TorqueAt(double t) const;
  double end_time_s() const { return switch_times_s.empty() ? 0.0 : switch_times_s.back(); }
  bool IsValid(std::string* error) const;
};

/// Bang-bang (3.45)-(3.47): +M0 until tau1, -M0 until tau2 = 2 tau1, with
/// tau1 = sqrt(2 I_A (angle/2) / M0) so that the rigid antenna of inertia I_A
/// turns through `angle_rad` and stops.
TorqueProfile BangBangProfile(double torque_Nm, double rigid_inertia_kgm2, double angle_rad);

/// Bang-coast-bang: +M0 until switch_off_s, coast until switch_on_s, then
/// -M0 for as long as it accelerated (the rigid antenna stops).
TorqueProfile BangCoastBangProfile(double torque_Nm, double switch_off_s, double switch_on_s);

/// The symmetric rest-to-rest bang-bang with several switches, the form of
/// the time-optimal slews of a rigid body with flexible modes: u = +-M0
/// alternating, starting with +M0, switching at s_1 T < ... < s_k T inside
/// the first half and at T/2, and antisymmetric about T/2
/// (u(T - t) = -u(t)), so the rigid antenna ends at rest whatever the s_i.
/// T follows from the angle in closed form: with the normalized profile
/// v(s) = u(sT)/M0, alpha = (M0 T^2 / I_A) A, A = int_0^1/2 (1 - 2 s) v(s) ds
/// (a segment [a, b] adds sign (b - a)(1 - a - b)), so T = sqrt(I_A alpha /
/// (M0 A)). `fractions` are s_1 < ... < s_k in (0, 1/2); none gives the
/// bang-bang of (3.45)-(3.47). Throws std::invalid_argument if the
/// fractions are not strictly increasing inside (0, 1/2) or give A <= 0 (no
/// net forward rotation).
/// `middle_shift_s` moves the switch at T/2 to T/2 + shift (T unchanged):
/// the rigid antenna then ends with the rate 2 M0 shift / I_A, which the
/// slew design uses to cancel the rate the nonlinear coupling leaves
/// (design/slew.md); it must stay inside the two middle segments.
TorqueProfile SymmetricSwitchProfile(double torque_Nm, double rigid_inertia_kgm2, double angle_rad,
                                     const std::vector<double>& fractions, double middle_shift_s = 0.0);

/// A of SymmetricSwitchProfile (dimensionless): 1/4 for the bang-bang.
double SymmetricSwitchAngleFactor(const std::vector<double>& fractions);

/// The rigid antenna's pitch angle and rate under `profile` [rad, rad/s]:
/// alpha'' = u(t) / I_A, alpha(0) = alpha'(0) = 0 (3.1).
struct RigidPitch {
  double angle_rad = 0.0;
  double rate_rad_s = 0.0;
};
RigidPitch RigidPitchAt(const TorqueProfile& profile, double rigid_inertia_kgm2, double t);

}  // namespace antenna

#endif  // ANTENNA_SIM_TORQUE_PROFILE_H_
