#ifndef ANTENNA_JOBS_DESIGN_JOB_H_
#define ANTENNA_JOBS_DESIGN_JOB_H_

// Job "design": a gain vector for the gimbal motor (section 5), by EIGOP or
// by an optimization formulation, always verified afterwards by simulation
// of the linear and the nonlinear closed loop (motor clipped at u_max).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/option_schema.h"
#include "core/run_control.h"
#include "design/closed_loop.h"
#include "design/eigop.h"
#include "design/formulation.h"
#include "design/multi_start.h"
#include "design/recheck.h"
#include "design/solve_gain_problem.h"
#include "jobs/response_job.h"
#include "jobs/robust_design.h"
#include "model/antenna_model.h"

namespace antenna {

/// How a design job ended. Only kConverged is a success: the solver's own
/// criterion was met, the re-check passed and the verification finished
/// inside the limits.
enum class DesignTermination {
  kConverged,
  kBudgetExhausted,     ///< evaluation, iteration or time cap of the solver
  kNoProgress,          ///< the solver returned its start
  kSolverFailed,        ///< the solver (or EIGOP) ended in an error
  kRecheckFailed,       ///< the re-check on the fine grid finds a violation
  kStartFailed,         ///< no start: the EIGOP start or the own maneuver failed, or no start could be evaluated
  kVerificationFailed,  ///< a verification run did not complete, or exceeded u_max
  kTimeLimit,           ///< antenna run --time-limit
  kUnstableLoop,        ///< the designed loop is not stable (kStabilityFloorPerS)
};
inline constexpr EnumNames<DesignTermination, 9> kDesignTerminationNames{{{
    {DesignTermination::kConverged, "converged"},
    {DesignTermination::kBudgetExhausted, "budget_exhausted"},
    {DesignTermination::kNoProgress, "no_progress"},
    {DesignTermination::kSolverFailed, "solver_failed"},
    {DesignTermination::kRecheckFailed, "recheck_failed"},
    {DesignTermination::kStartFailed, "start_failed"},
    {DesignTermination::kVerificationFailed, "verification_failed"},
    {DesignTermination::kTimeLimit, "time_limit"},
    {DesignTermination::kUnstableLoop, "unstable_loop"},
}}};
inline const char* ToString(DesignTermination t) { return kDesignTerminationNames.Name(t); }

/// The design methods (problem file: design.method): eigop, then the
/// registered objectives (design/formulation_registry.h).
const std::vector<std::string>& DesignMethodNames();

struct DesignVerificationInput {
  State initial_deviation{};  ///< post-maneuver state, th3 - alpha
  /// Instead: simulate the model's own bang-bang maneuver (30 Nm, 0 to the
  /// pitch angle) and start from its state at tau2.
  bool from_own_maneuver = false;
  double horizon_s = 120.0;
  int output_points = 2401;
  double saturation_Nm = 30.0;  ///< the nonlinear check clips the motor here
  IntegratorOptions integrator;
};
/// The scalar keys of `verification:` (core/option_schema.h).
const OptionSchema<DesignVerificationInput>& DesignVerificationSchema();

struct DesignJobInput {
  double pitch_angle_rad = 1.5707963267948966;
  std::string method = "eigop";  ///< eigop | min_norm | max_decay | min_peak_torque
  EigopOptions eigop;            ///< eigop; also the default start of the others
  FormulationOptions formulation;  ///< kind, limits, samples (z0 from verification)
  SolverOptions solver;
  /// Start of an optimization; unset: the EIGOP design with `eigop`.
  std::optional<Vector8d> initial_gains;
  DesignVerificationInput verification;
  /// Multi-start (optimization methods; design/multi_start.h): start 0 is
  /// `initial_gains` or the EIGOP design, then the EIGOP family, then seeded
  /// random perturbations; every start is the same whatever the thread
  /// count. The best converged start that passes the re-check is the design.
  /// 16 by default: on the four benchmark problems with a torque limit the
  /// best of 16 starts equals the best of 64 for max_decay on both models
  /// (design/gain-design.md, "Multi-start").
  int starts = 16;
  std::uint64_t seed = 1;
  /// Threads for the starts (0: all cores). Ipopt starts run one at a time.
  int threads = 0;
  static constexpr int kMaxStarts = 256;
  /// A robust design (jobs/robust_design.h): set by `models:`,
  /// `uncertainty:` or `robust:` in the problem file.
  std::optional<RobustDesignOptions> robust;
  /// Set by the job runner: the time limit and progress (not from YAML).
  const RunControl* control = nullptr;

  /// Errors name the problem-file key (design.*, verification.*,
  /// integrator.*) first.
  bool IsValid(std::string* error) const;
};
/// The multi-start's keys of `design:` (core/option_schema.h): starts, threads.
const OptionSchema<DesignJobInput>& DesignStartsSchema();

/// One start of a multi-start design.
struct DesignStart {
  Vector8d initial_gains = Vector8d::Zero();  ///< report units
  std::string origin;                         ///< see StartPoint::origin
  Vector8d gains = Vector8d::Zero();          ///< where the solver ended
  DesignTermination termination = DesignTermination::kSolverFailed;
  std::string solver_termination;
  /// Why the start could not be solved (start_failed), else empty.
  std::string message;
  /// In natural units: the slowest decay rate [1/s] (max_decay), the peak
  /// torque on the fine grid [Nm] (min_peak_torque), or 1/2 (g - g_ref)^T W
  /// (g - g_ref) (min_norm); at the start gains and where the solver ended.
  double objective_at_start = 0.0;
  double objective = 0.0;
  int restarts = 0;  ///< SolverOptions::max_restarts used
  int polish_steps = 0, polish_accepted = 0;  ///< OptimizationResult::polish_steps, polish_accepted
  double constraint_violation = 0.0;  ///< as the re-check computes it
  int iterations = 0, evaluations = 0;
  double wall_time_s = 0.0;
  /// The engine's first-order check where the solver ended (scaled
  /// variables, design/kkt_check.h).
  KktReport kkt;
  double slack_lag = 0.0;  ///< OptimizationResult::slack_lag
  /// False for a start that began after the time limit and did nothing
  /// (termination time_limit; no objective, no violation to report).
  bool started = true;
};

struct DesignJobResult {
  ModelVariant variant = ModelVariant::kConsistent;
  std::string method, solver;
  DesignTermination termination = DesignTermination::kSolverFailed;
  bool success = false;  ///< termination == kConverged
  std::string message;
  /// False when no gain vector came out (start_failed): the gains, the
  /// closed loop and the verification are then absent from the summary.
  bool has_gains = false;
  /// The verification ran (has_gains, and the post-maneuver state exists).
  bool verified = false;
  int iterations = 0, evaluations = 0;
  double design_wall_time_s = 0.0;
  Vector8d gains_report = Vector8d::Zero();
  Vector8d gains_si = Vector8d::Zero();
  /// The controller the gains are (design.controller): its structure's
  /// name and its state-space realisation (design/controller.h).
  std::string controller_structure;
  StateSpaceSystem controller;
  EigopSummary eigop;  ///< for method eigop
  ClosedLoopReport closed_loop;
  ResponseJobResult linear;     ///< verification, no saturation
  ResponseJobResult nonlinear;  ///< verification, clipped at u_max
  /// Recomputed after the solve, never taken from the solver: the largest of
  /// max(0, peak |u| - u_max) [Nm] on a grid 10 times finer than the
  /// constraint samples and max(0, beta_min - beta_k) over the modes.
  double constraint_violation = 0.0;
  std::string solver_termination;  ///< what the solver itself reported
  /// The design's objective in natural units (see DesignStart), and at
  /// the start it came from (optimization methods).
  double objective = 0.0, objective_at_start = 0.0;
  std::vector<DesignStart> starts;  ///< every start (optimization methods)
  int best_start = -1;              ///< the start the design is taken from
  State initial_deviation{};          ///< the verification's initial state
  /// Loop margins at the motor input on the (nominal) model, and L(j w) for
  /// the Bode and Nyquist plots; only for a stable closed loop.
  std::optional<LoopMargins> margins;
  std::vector<LoopFrequencyPoint> loop_response;
  /// The model set, the refinement and the dense check (robust designs).
  std::optional<RobustDesignResult> robust;
};

DesignJobResult RunDesignJob(const AntennaModel& model, const DesignJobInput& input);

/// The verification's initial state: given, or the model's own bang-bang
/// maneuver's state at tau2 (unset, with the reason in `why`, if that
/// simulation did not complete).
std::optional<State> DesignPostManeuverState(const AntennaModel& model, const DesignJobInput& in, std::string* why);

/// The robust design (jobs/robust_design.h) up to the gains: the design
/// set, the refinement, the members at the design and the dense check.
/// RunDesignJob adds the closed loop and the verification on the nominal.
DesignJobResult RunRobustDesignJob(const AntennaModel& nominal, const DesignJobInput& in);

/// The verification of a design (r->gains_si, r->initial_deviation) by the
/// linear and the clipped nonlinear simulation on `model`.
void VerifyDesign(const AntennaModel& model, const DesignJobInput& in, const FormulationOptions* formulation,
                  DesignJobResult* r);

/// The starts of a multi-start optimization, solved.
/// The termination of a design none of whose starts could be evaluated:
/// the first start's if it is start_failed or time_limit (the limit came
/// before any start was evaluated), else solver_failed.
DesignTermination NoStartTermination(const std::vector<DesignStart>& starts);

struct DesignStartsResult {
  std::vector<DesignStart> starts;  ///< one per point, in order
  /// The best converged start that passes the re-check (the lowest index
  /// among equals; found = true); if none, the best point any start
  /// reached (found = false): the best objective among the feasible ones,
  /// else the least re-check violation; -1 if no start could be evaluated.
  int best_start = -1;
  bool found = false;
};

/// The design's solver options for a run under `in.control`: the solver
/// reports to it and its own time cap (`max_time_s`) is cut to the time
/// the job has left (at least 1 ms).
SolverOptions SolverOptionsFor(const DesignJobInput& in);

/// Solves the formulation from every point on `members` (one member: the
/// nominal design; several: the robust formulations), on a thread pool of
/// `threads` (0: all cores; Ipopt runs one start at a time). Each start is
/// re-checked on every member (RecheckMembers); the result is the same for
/// any thread count.
DesignStartsResult SolveDesignStarts(const std::vector<FormulationMember>& members, const FormulationOptions& formulation,
                                     const SolverOptions& solver, const std::vector<StartPoint>& points, int threads,
                                     const RunControl* control);

}  // namespace antenna

#endif  // ANTENNA_JOBS_DESIGN_JOB_H_
