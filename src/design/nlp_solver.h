#ifndef ANTENNA_DESIGN_NLP_SOLVER_H_
#define ANTENNA_DESIGN_NLP_SOLVER_H_

// One interface for every nonlinear program the project solves (Drake's
// SolverInterface in small): the gain designs (design/solve_gain_problem.h),
// the robust worst-case refinement (jobs/robust_design.cc), the slew design
// and its linear starts (design/slew_design.cc). The mast identification
// stays on Ceres (a least-squares problem). A solver is made by name from
// one registry (MakeNlpSolver, design/nlp_solver.cc); what it can do is its
// SolverTraits. The families: NLopt (design/nlopt_solver.cc) and Ipopt
// (design/ipopt_solver.cc).
//
//   minimize (or maximize)  f(x)
//   subject to              c_i(x) <= 0,  i < inequalities
//                           lower <= x <= upper

#include <functional>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/run_control.h"

namespace antenna {

/// How a solver run ended, in the solver's own terms mapped to three cases.
enum class SolverEnding {
  kConverged,        ///< its convergence criterion was met (NLopt SUCCESS/FTOL/XTOL/STOPVAL, Ipopt Solve_Succeeded/Acceptable)
  kBudgetExhausted,  ///< evaluation, iteration or time cap
  kFailed,           ///< any other ending (errors, infeasibility, roundoff)
};
inline constexpr EnumNames<SolverEnding, 3> kSolverEndingNames{{{
    {SolverEnding::kConverged, "converged"},
    {SolverEnding::kBudgetExhausted, "budget_exhausted"},
    {SolverEnding::kFailed, "failed"},
}}};

/// What a solver can do (one table per solver family; no solver name is
/// compared for it anywhere else): safe to run in several threads at once,
/// needs no derivatives, takes equality constraints.
struct SolverTraits {
  bool thread_safe = true;
  bool derivative_free = false;
  bool equality_constraints = false;
  /// Takes inequality rows c(x) <= 0 (LN_BOBYQA takes bounds only).
  bool inequality_constraints = true;
};

struct NlpProblem {
  int variables = 0;
  std::vector<double> lower, upper;  ///< empty: unbounded
  bool maximize = false;
  /// f(x); when `gradient` is not null (gradient solvers), also df/dx.
  std::function<double(const double* x, double* gradient)> objective;
  int inequalities = 0;
  /// c(x) into `values` (inequalities rows); when `jacobian` is not null,
  /// also dc/dx row-major (inequalities x variables).
  std::function<void(const double* x, double* values, double* jacobian)> constraints;
  /// Asked after `constraints` at x: true when the functions could not be
  /// evaluated there (their values are then a step-back signal). Ipopt is
  /// told the point is invalid and shortens its step. Null: always valid.
  std::function<bool()> last_point_invalid;
};

struct NlpOptions {
  double xtol_rel = 1e-8;    ///< 0: not used (Ipopt: its `tol` is the larger of the two)
  double ftol_rel = 0.0;     ///< 0: not used
  int max_evaluations = 1000;  ///< NLopt: objective evaluations; Ipopt: iterations
  double max_time_s = 0.0;   ///< 0: no cap of the solver's own
  /// Stop once f reaches this (minimize: at or below); unset: not used.
  std::optional<double> stop_value;
  /// The derivative-free methods' first steps; empty: the solver's own.
  std::vector<double> initial_step;
  double constraint_tolerance = 0.0;  ///< of every row
  /// Checked at every objective evaluation: the solver is stopped once the
  /// time is up (null: none). Its Report lines name `progress_what`.
  const RunControl* control = nullptr;
  std::string progress_what;
};

struct NlpResult {
  SolverEnding ending = SolverEnding::kFailed;
  std::string termination;  ///< the solver's own code ("XTOL_REACHED", "Solve_Succeeded")
  /// The solver stopped at its rounding limit (NLopt ROUNDOFF_LIMITED): an
  /// ending of kFailed whose point callers may keep.
  bool roundoff_limited = false;
  std::vector<double> x;     ///< where it ended
  double objective = 0.0;    ///< f(x) as the solver last saw it
  int evaluations = 0;       ///< objective evaluations
  /// What NlpOptions::max_evaluations counts: NLopt's objective
  /// evaluations, Ipopt's iterations.
  int iterations = 0;
};

class NlpSolver {
 public:
  virtual ~NlpSolver() = default;
  /// The registry name ("LD_SLSQP", "LN_BOBYQA", "ipopt", ...).
  virtual const std::string& name() const = 0;
  /// As summaries name it: "nlopt LD_SLSQP", "ipopt".
  virtual std::string display_name() const = 0;
  virtual SolverTraits traits() const = 0;
  /// Solves from x0. An exception thrown by the problem's functions stops
  /// the solver and is rethrown from here (TimeLimitReached included); a
  /// stop by `options.control` ends with kBudgetExhausted.
  virtual NlpResult Solve(const NlpProblem& problem, const std::vector<double>& x0,
                          const NlpOptions& options) const = 0;
};

/// The solver of `name`: the NLopt algorithms LD_SLSQP, LD_MMA, LD_CCSAQ,
/// AUGLAG (LD_AUGLAG with LD_MMA inside), LN_COBYLA, LN_BOBYQA (bounds
/// only), and ipopt. Throws std::invalid_argument for another name, listing
/// the names.
std::unique_ptr<NlpSolver> MakeNlpSolver(const std::string& name);
/// Every name MakeNlpSolver accepts, in registry order.
std::vector<std::string> NlpSolverNames();

}  // namespace antenna

#endif  // ANTENNA_DESIGN_NLP_SOLVER_H_
