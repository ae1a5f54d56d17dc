#include "sim/input_shaping.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <numbers>
#include <stdexcept>

namespace antenna {

Shaper MakeShaper(ShaperKind kind, double omega, double v) {
  if (!(omega > 0.0 && std::isfinite(omega))) throw std::invalid_argument("shaper: the mode's frequency must be positive");
  if (!(v >= 0.0 && v < 1.0)) throw std::invalid_argument("shaper: the EI tolerance must be in [0, 1)");
  const double half = std::numbers::pi / omega;  // T/2
  switch (kind) {
    case ShaperKind::kZv:
      return {{0.0, half}, {0.5, 0.5}};
    case ShaperKind::kZvd:
      return {{0.0, half, 2.0 * half}, {0.25, 0.5, 0.25}};
    case ShaperKind::kEi:
      return {{0.0, half, 2.0 * half}, {0.25 * (1.0 + v), 0.5 * (1.0 - v), 0.25 * (1.0 + v)}};
  }
  throw std::invalid_argument("shaper: unknown kind");
}

Shaper Convolve(const Shaper& a, const Shaper& b) {
  std::map<double, double> impulses;
  for (size_t i = 0; i < a.times_s.size(); ++i)
    for (size_t j = 0; j < b.times_s.size(); ++j) impulses[a.times_s[i] + b.times_s[j]] += a.amplitudes[i] * b.amplitudes[j];
  Shaper out;
  for (const auto& [t, amp] : impulses) {
    // Times equal to rounding are one impulse.
    if (!out.times_s.empty() && t - out.times_s.back() <= 1e-12 * std::max(1.0, t)) {
      out.amplitudes.back() += amp;
      continue;
    }
    out.times_s.push_back(t);
    out.amplitudes.push_back(amp);
  }
  return out;
}

TorqueProfile ShapeProfile(const TorqueProfile& p, const Shaper& s) {
  std::vector<double> breaks;
  for (double ts : s.times_s)
    for (double tp : p.switch_times_s) breaks.push_back(tp + ts);
  std::sort(breaks.begin(), breaks.end());
  TorqueProfile out;
  for (double t : breaks) {
    if (!out.switch_times_s.empty() && t - out.switch_times_s.back() <= 1e-9 * std::max(1.0, t)) continue;
    out.switch_times_s.push_back(t);
  }
  for (size_t k = 0; k + 1 < out.switch_times_s.size(); ++k) {
    const double mid = 0.5 * (out.switch_times_s[k] + out.switch_times_s[k + 1]);
    double u = 0.0;
    for (size_t i = 0; i < s.times_s.size(); ++i) u += s.amplitudes[i] * p.TorqueAt(mid - s.times_s[i]);
    out.torques_Nm.push_back(u);
  }
  return out;
}

double ResidualVibration(const Shaper& s, double omega) {
  std::complex<double> sum = 0.0;
  for (size_t i = 0; i < s.times_s.size(); ++i) sum += s.amplitudes[i] * std::exp(std::complex<double>(0.0, omega * s.times_s[i]));
  return std::abs(sum);
}

TorqueProfile CoastProfile(double torque, double inertia, double angle, double coast) {
  if (!(coast >= 0.0)) throw std::invalid_argument("coast: must be >= 0 s");
  // (M/I) tau^2 + (M/I) coast tau - angle = 0.
  const double a = torque / inertia;
  const double tau = 0.5 * (-coast + std::sqrt(coast * coast + 4.0 * angle / a));
  if (coast == 0.0) return {{0.0, tau, 2.0 * tau}, {torque, -torque}};
  return {{0.0, tau, tau + coast, 2.0 * tau + coast}, {torque, 0.0, -torque}};
}

}  // namespace antenna
