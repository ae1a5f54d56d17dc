#ifndef ANTENNA_DESIGN_SLEW_DESIGN_H_
#define ANTENNA_DESIGN_SLEW_DESIGN_H_

// The slew design on the nonlinear model (design/slew.md): a symmetric
// rest-to-rest profile (SymmetricSwitchProfile), optionally shaped, whose
// final-angle trim and middle-switch shift bring the rigid mode to rest at
// the target, and whose switch fractions (design.switches > 0) are NLopt
// LN_COBYLA variables; every candidate is simulated on the nonlinear 4-DOF
// model with the damping that follows the slew.
//
//   minimize   T(s, trim)                       (closed form, torque_profile.h)
//   subject to e_max(s, trim) = max over the models and t in
//              [T + delay, T + delay + window] of |dish pointing error(t)|
//              <= margin * band
//              s_1 < s_2 < ... < s_k inside (0, 1/2)
//
// What works on this structure is switches: 0 with a shaper (ZVD on mode 1,
// ZV on modes 2 and 3): only the corrections are designed (quiet in 160.6 s
// on report-1992). The multi-switch design (switches > 0, the default 2)
// is kept for comparison: switch-time cancellation needs phase coherence
// over the 150 s slew while the modes move (0.455 -> 0.490 rad/s), and it
// leaves 2.5 mrad (design/slew.md). Each start runs two phases: first e_max
// is minimized until it meets the constraint, then T inside it. Starts run
// on the pool (core/parallel_for.h); each is deterministic, so the result
// does not depend on the thread count.

#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/option_schema.h"
#include "core/run_control.h"
#include "sim/slew.h"
#include "model/antenna_model.h"

namespace antenna {

/// Defaults and bounds of the slew design (problem file `design:`).
struct SlewDesignOptions {
  /// s_i per half, [0, kMaxSwitchFractions]; 0: the (shaped) bang-bang,
  /// only the final-angle correction is designed.
  int switches = 2;
  int starts = 8;                ///< [1, kMaxStarts]; start 0 is evenly spaced, the others random
  unsigned seed = 1;             ///< of the random starts
  double window_s = 60.0;        ///< how long the error is held, (0, 1000] s
  /// The window starts this long after the slew ends, [0, 1000] s: 0 asks
  /// for quiet at once; a delay lets the damping settle the residual
  /// vibration first.
  double window_delay_s = 0.0;
  double margin = 0.5;           ///< e_max <= margin * band, (0, 1]
  int max_evaluations = 400;     ///< per start and phase, [10, 100000]
  double output_step_s = 0.05;   ///< sampling of the pointing error, (0, 1] s
  /// Robust option: the constraint holds on the nominal model and on every
  /// model with lambda1, lambda2, lambda4 scaled by these factors, [0.1, 10].
  std::vector<double> stiffness_scalings;
  /// With stiffness_scalings: the final-angle and rate correction from the
  /// errors averaged over all the models instead of the nominal model's.
  bool robust_correction = false;
  int threads = 0;               ///< 0: all cores, else [1, 64]
  /// The candidates' simulations (looser than the verification's default).
  IntegratorOptions integrator = [] {
    IntegratorOptions o;
    o.relative_tolerance = 1e-9;
    o.absolute_tolerance = 1e-11;
    return o;
  }();
  const RunControl* control = nullptr;  ///< time limit (set by the job runner)

  static constexpr int kMaxStarts = 64;
  /// Errors name the problem-file key first (design.*).
  bool IsValid(std::string* error) const;
};
/// The scalar keys of the slew design's `design:` (core/option_schema.h).
const OptionSchema<SlewDesignOptions>& SlewDesignOptionSchema();

enum class SlewDesignTermination { kConverged, kInfeasible, kSolverFailed, kTimeLimit };
inline constexpr EnumNames<SlewDesignTermination, 4> kSlewDesignTerminationNames{{{
    {SlewDesignTermination::kConverged, "converged"},
    {SlewDesignTermination::kInfeasible, "infeasible"},
    {SlewDesignTermination::kSolverFailed, "solver_failed"},
    {SlewDesignTermination::kTimeLimit, "time_limit"},
}}};

struct SlewDesignStart {
  std::vector<double> initial_fractions;
  std::vector<double> fractions;
  double angle_trim_rad = 0.0;
  double middle_shift_s = 0.0;
  double slew_end_s = 0.0;          ///< T at the end of the start
  double max_pointing_error_rad = 0.0;  ///< e_max at the end of the start
  /// Where e_max is reached, in s after the slew's end (over the models).
  double max_error_after_slew_s = 0.0;
  /// From this long after the slew's end on [s], the error stays within
  /// margin * band up to the window's end on every model: the window this
  /// profile reaches (<= window_delay_s where the constraint holds); -1 if
  /// the error is outside at the window's end.
  double within_bound_after_s = -1.0;
  int evaluations = 0;              ///< both phases
  SlewDesignTermination termination = SlewDesignTermination::kSolverFailed;
  std::string message;
  double wall_time_s = 0.0;
};

struct SlewDesignResult {
  std::vector<SlewDesignStart> starts;
  int best_start = -1;  ///< the shortest converged slew; -1 if none converged
  /// If none converged: the start with the least pointing error after the
  /// slew (-1 if no start could be evaluated), for the job to show.
  int least_error_start = -1;
  int evaluations = 0;
  double wall_time_s = 0.0;
};

/// Designs the slew of `base` (angle, torque, band, damping gains in SI)
/// on `model`. Throws std::invalid_argument if `options` or `base` fail
/// IsValid.
SlewDesignResult DesignSymmetricSlew(const AntennaModel& model, const SlewOptions& base,
                                     const SlewDesignOptions& options);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_SLEW_DESIGN_H_
