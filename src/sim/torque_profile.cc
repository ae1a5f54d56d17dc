#include "sim/torque_profile.h"

#include <cmath>

namespace antenna {

double TorqueProfile::TorqueAt(double t) const {
  for (size_t i = 0; i < torques_Nm.size(); ++i) {
    if (t >= switch_times_s[i] && t < switch_times_s[i + 1]) return torques_Nm[i];
  }
  return 0.0;
}

bool TorqueProfile::IsValid(std::string* error) const {
  if (torques_Nm.empty()) return true;
  if (switch_times_s.size() != torques_Nm.size() + 1) {
    if (error) *error = "a torque profile needs one more switch time than torques";
    return false;
  }
  for (size_t i = 0; i < switch_times_s.size(); ++i) {
    if (!std::isfinite(switch_times_s[i]) || (i > 0 && !(switch_times_s[i] > switch_times_s[i - 1]))) {
      if (error) *error = "switch times must be finite and strictly increasing";
      return false;
    }
  }
  for (double u : torques_Nm) {
    if (!std::isfinite(u)) {
      if (error) *error = "torques must be finite";
      return false;
    }
  }
  return true;
}

TorqueProfile BangBangProfile(double torque_Nm, double inertia, double angle_rad) {
  const double tau1 = std::sqrt(inertia * angle_rad / torque_Nm);  // (3.47), alpha1 = angle/2
  return {{0.0, tau1, 2.0 * tau1}, {torque_Nm, -torque_Nm}};
}

TorqueProfile BangCoastBangProfile(double torque_Nm, double switch_off_s, double switch_on_s) {
  return {{0.0, switch_off_s, switch_on_s, switch_on_s + switch_off_s},
          {torque_Nm, 0.0, -torque_Nm}};
}

RigidPitch RigidPitchAt(const TorqueProfile& p, double inertia, double t) {
  RigidPitch s;
  double time = p.switch_times_s.empty() ? t : p.switch_times_s.front();
  if (t <= time) return s;
  for (size_t i = 0; i < p.torques_Nm.size() && time < t; ++i) {
    const double dt = std::min(t, p.switch_times_s[i + 1]) - time;
    const double acc = p.torques_Nm[i] / inertia;
    s.angle_rad += s.rate_rad_s * dt + 0.5 * acc * dt * dt;
    s.rate_rad_s += acc * dt;
    time += dt;
  }
  if (t > time) s.angle_rad += s.rate_rad_s * (t - time);
  return s;
}

}  // namespace antenna
