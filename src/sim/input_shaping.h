#ifndef ANTENNA_SIM_INPUT_SHAPING_H_
#define ANTENNA_SIM_INPUT_SHAPING_H_

// Slew profiles for a flexible structure: the bang-coast-bang of section 3.7
// and input shapers (Singer & Seering 1990; the EI shaper of Singer,
// Seering & Pao) convolved with the rigid-body bang-bang.
//
// A shaper is a sequence of impulses A_i at t_i (sum A_i = 1, A_i > 0). The
// shaped command is u(t) = sum_i A_i u0(t - t_i): with u0 bang-bang at +-M,
// |u| <= M, and the rigid body still turns through the same angle and ends at
// rest (the total impulse and its first moment scale alike), t_n later.
// For an undamped mode omega the residual vibration after the command, as a
// fraction of the unshaped command's, is V(omega) = |sum_i A_i e^{i omega t_i}|.

#include <string>
#include <vector>

#include "core/enum_names.h"
#include "sim/torque_profile.h"

namespace antenna {

enum class ShaperKind { kZv, kZvd, kEi };
inline constexpr EnumNames<ShaperKind, 3> kShaperKindNames{{{
    {ShaperKind::kZv, "zv"},
    {ShaperKind::kZvd, "zvd"},
    {ShaperKind::kEi, "ei"},
}}};

struct Shaper {
  std::vector<double> times_s;     ///< ascending, times_s[0] = 0
  std::vector<double> amplitudes;  ///< positive, summing to 1
  double duration_s() const { return times_s.empty() ? 0.0 : times_s.back(); }
};

/// The shaper of one undamped mode of circular frequency omega [rad/s]:
/// ZV [1/2, 1/2] at [0, T/2]; ZVD [1/4, 1/2, 1/4] at [0, T/2, T]; EI
/// [(1+V)/4, (1-V)/2, (1+V)/4] at [0, T/2, T] with the tolerable residual
/// V (0 <= V < 1; 0.05 by default). Throws std::invalid_argument for
/// omega <= 0 or V out of range.
Shaper MakeShaper(ShaperKind kind, double omega_rad_s, double ei_tolerance = 0.05);

/// The convolution of two shapers (multi-mode shaping): impulses at every
/// t_i + t_j with A_i A_j, coincident times merged.
Shaper Convolve(const Shaper& a, const Shaper& b);

/// sum_i A_i u(t - t_i) as a piecewise-constant profile (breakpoints merged,
/// zero-length segments dropped).
TorqueProfile ShapeProfile(const TorqueProfile& profile, const Shaper& shaper);

/// V(omega) of the shaper: the undamped residual vibration fraction.
double ResidualVibration(const Shaper& shaper, double omega_rad_s);

/// Section 3.7: accelerate, coast for `coast_s`, decelerate as long as it
/// accelerated, the acceleration time chosen so that the rigid antenna of
/// inertia I_A turns through `angle_rad` and stops:
///   (M / I_A)(tau_a^2 + tau_a coast) = angle.
/// coast 0 is the bang-bang. Throws std::invalid_argument for a negative coast.
TorqueProfile CoastProfile(double torque_Nm, double rigid_inertia_kgm2, double angle_rad, double coast_s);

}  // namespace antenna

#endif  // ANTENNA_SIM_INPUT_SHAPING_H_
