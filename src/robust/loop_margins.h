#ifndef ANTENNA_ROBUST_LOOP_MARGINS_H_
#define ANTENNA_ROBUST_LOOP_MARGINS_H_

// Classical and disk margins of the single-input loop broken at the motor.
// With z' = F z + d u (F = A^-1 B0, d = A^-1 [0; b], 8 x 8 and 8 x 1) and
// u = -k . z (k = m L^3 g in SI), the loop transfer function is
//
//   L(s) = k^T (s I - F)^-1 d,     closed loop: 1 + L(s) = 0
//
// (negative feedback, the convention of python-control's
// stability_margins and MATLAB's margin/allmargin). Margins presume a
// stable closed loop and are computed only for one.
//
//   gain margin   1 / |L(j w_pc)| at a phase crossover (L real, < 0); of
//                 several, the one closest to 1 in the log sense (a value
//                 below 1 is a gain-reduction margin)
//   phase margin  180 deg + arg L(j w_gc) at a gain crossover |L| = 1, in
//                 (-180, 180]; of several, the smallest in absolute value
//   delay margin  min over gain crossovers of the lag that reaches -1,
//                 PM (or PM + 360 deg where PM <= 0) in rad, over w_gc
//                 (MATLAB's allmargin)
//   stability     min_w |1 + L(j w)| = 1 / ||S||_inf
//   disk (skew 0) alpha = 1 / max_w |S(j w) - 1/2|, S = 1 / (1 + L); the
//                 loop tolerates every gain f = (1 + delta/2) / (1 - delta/2)
//                 with |delta| < alpha: disk gain margin (1 + alpha/2) /
//                 (1 - alpha/2), disk phase margin 2 atan(alpha/2)
//                 (python-control's disk_margins with skew = 0)
//
// Crossovers are found on a logarithmic grid and refined by bisection; a
// bracket holding an undamped open-loop pole (where |L| passes through
// infinity and its phase jumps) is not a crossover, nor is a phase
// crossover with |L| below 1e-6 (a zero of L, where the phase is rounding;
// a gain margin above 120 dB is not stated).

#include <limits>
#include <string>
#include <vector>

#include "design/closed_loop.h"
#include "linear/state_space.h"

namespace antenna {

/// The highest frequency a margin search reaches [rad/s].
inline constexpr double kMaxLoopFrequencyRadS = 1e8;

struct LoopMarginOptions {
  double min_frequency_rad_s = 1e-3;
  /// The margins' grid reaches at least this, and always 10 times the
  /// loop's fastest mode (|lambda| of the plant's and the controller's
  /// states), so that no crossover of a fast mode is left out; at most
  /// kMaxLoopFrequencyRadS. The frequency responses stop here.
  double max_frequency_rad_s = 1e3;
  /// Grid points per decade (refinement by bisection to 1e-12 relative).
  int points_per_decade = 400;

  bool IsValid(std::string* error) const;
};

struct LoopMargins {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  bool closed_loop_stable = false;
  /// Present (finite) only where the crossover exists.
  double gain_margin = kInf, phase_crossover_rad_s = kInf;
  double phase_margin_deg = kInf, gain_crossover_rad_s = kInf;
  double delay_margin_s = kInf, delay_crossover_rad_s = kInf;
  double stability_margin = 0.0, stability_frequency_rad_s = 0.0;
  double disk_alpha = 0.0, disk_gain_margin = 1.0, disk_phase_margin_deg = 0.0, disk_frequency_rad_s = 0.0;
  /// Every crossover found (frequency, value): gain margins at phase
  /// crossovers, phase margins [deg] at gain crossovers.
  std::vector<std::pair<double, double>> gain_margins, phase_margins;
};

/// L(j w) for gains in report units.
std::complex<double> LoopTransfer(const DesignPlant& plant, const Vector8d& gains, double omega_rad_s);

/// L(j w) at `points_per_decade` logarithmically spaced frequencies over
/// [min_frequency_rad_s, max_frequency_rad_s] of `options` (Bode and
/// Nyquist plots).
struct LoopFrequencyPoint {
  double omega_rad_s = 0.0;
  std::complex<double> value;
};
std::vector<LoopFrequencyPoint> LoopFrequencyResponse(const DesignPlant& plant, const Vector8d& gains,
                                                      const LoopMarginOptions& options = {},
                                                      int points_per_decade = 100);

/// The margins of the loop at the motor of `plant` closed by `gains`
/// (report units). Throws std::invalid_argument for invalid options.
LoopMargins ComputeLoopMargins(const DesignPlant& plant, const Vector8d& gains,
                               const LoopMarginOptions& options = {});

/// The same for any plant and any controller of some of its outputs
/// (linear/state_space.h: the loop broken at the plant input the
/// controller drives, L = LoopAtInput(plant, controller), evaluated by
/// linear/frequency_response.h; stability from Feedback(plant,
/// controller)). The 4-DOF forms above are these with
/// DesignPlantSystem(plant) and the state feedback m L^3 g. Throws
/// std::invalid_argument for invalid options or signals that do not
/// connect.
LoopMargins ComputeLoopMargins(const StateSpaceSystem& plant, const StateSpaceSystem& controller,
                               const LoopMarginOptions& options = {});
std::vector<LoopFrequencyPoint> LoopFrequencyResponse(const StateSpaceSystem& plant,
                                                      const StateSpaceSystem& controller,
                                                      const LoopMarginOptions& options = {},
                                                      int points_per_decade = 100);

}  // namespace antenna

#endif  // ANTENNA_ROBUST_LOOP_MARGINS_H_
