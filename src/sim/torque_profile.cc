#include "sim/torque_profile.h"

#include <cmath>
#include <stdexcept>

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

double SymmetricSwitchAngleFactor(const std::vector<double>& fractions) {
  double a = 0.0, start = 0.0, sign = 1.0;
  for (size_t i = 0; i <= fractions.size(); ++i) {
    const double end = i < fractions.size() ? fractions[i] : 0.5;
    a += sign * (end - start) * (1.0 - start - end);
    start = end;
    sign = -sign;
  }
  return a;
}

TorqueProfile SymmetricSwitchProfile(double torque_Nm, double inertia, double angle_rad,
                                     const std::vector<double>& fractions, double middle_shift_s) {
  for (size_t i = 0; i < fractions.size(); ++i) {
    const double lo = i == 0 ? 0.0 : fractions[i - 1];
    if (!(fractions[i] > lo && fractions[i] < 0.5))
      throw std::invalid_argument("switch fractions must be strictly increasing inside (0, 1/2)");
  }
  const double a = SymmetricSwitchAngleFactor(fractions);
  if (!(a > 0.0)) throw std::invalid_argument("these switch fractions turn the antenna backwards (A <= 0)");
  const double total = std::sqrt(inertia * angle_rad / (torque_Nm * a));
  TorqueProfile p;
  p.switch_times_s.push_back(0.0);
  double sign = 1.0;
  std::vector<double> first_half_signs;
  for (double f : fractions) {
    p.switch_times_s.push_back(f * total);
    first_half_signs.push_back(sign);
    sign = -sign;
  }
  first_half_signs.push_back(sign);
  const double last_first_half = fractions.empty() ? 0.0 : fractions.back() * total;
  if (!(0.5 * total + middle_shift_s > last_first_half && 0.5 * total + middle_shift_s < total - last_first_half))
    throw std::invalid_argument("the middle switch's shift leaves the two middle segments");
  p.switch_times_s.push_back(0.5 * total + middle_shift_s);
  for (size_t i = fractions.size(); i-- > 0;) p.switch_times_s.push_back(total - fractions[i] * total);
  p.switch_times_s.push_back(total);
  for (double s : first_half_signs) p.torques_Nm.push_back(s * torque_Nm);
  for (size_t i = first_half_signs.size(); i-- > 0;) p.torques_Nm.push_back(-first_half_signs[i] * torque_Nm);
  return p;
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
