#ifndef ANTENNA_DESIGN_SOLVE_GAIN_PROBLEM_H_
#define ANTENNA_DESIGN_SOLVE_GAIN_PROBLEM_H_

// One solver run on a GainFormulation, through NlpSolver
// (design/nlp_solver.h): any solver of the registry that takes inequality
// rows (NLopt's LD_SLSQP, LD_MMA, LD_CCSAQ, AUGLAG, LN_COBYLA, and Ipopt).

#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/run_control.h"
#include "design/formulation.h"
#include "design/kkt_check.h"
#include "design/nlp_solver.h"

namespace antenna {

struct SolverOptions {
  std::string algorithm = "LD_SLSQP";  ///< a name of MakeNlpSolver's registry that takes inequality rows
  double relative_tolerance = 1e-8;
  /// NLopt: evaluations; Ipopt: iterations. Shared by the restarts.
  int max_evaluations = 3000;
  double max_time_s = 60.0;
  /// A run that ends in a solver error (NLopt ROUNDOFF_LIMITED, FAILURE;
  /// Ipopt restoration failures) after it moved is restarted from where it
  /// ended, with a fresh quasi-Newton state, at most this many times; the
  /// ending is the last run's. 0: no restart.
  int max_restarts = 3;
  /// After the runs, at most this many trust-region polish runs from a
  /// feasible end (design/gain-design.md: where the solver stalls near a
  /// cluster of ill-conditioned eigenvalues, a run inside a small box
  /// around the point still moves). 0: none.
  int polish_steps = 0;
  /// The first-order check at the end (design/kkt_check.h): a start whose
  /// end satisfies it is converged whatever the solver's flag.
  KktOptions kkt;
  /// Set by the design job, not from YAML: progress and the time limit
  /// (NLopt is stopped when it passes). Null: neither.
  const RunControl* control = nullptr;

  static constexpr int kMaxEvaluations = 1000000;  ///< bound on max_evaluations
  /// Errors name the problem-file key (in `design:`) first: solver, the
  /// schema's keys (SolverOptionSchema), kkt.<key>.
  bool IsValid(std::string* error) const;
};
/// The solver's scalar keys of `design:` (core/option_schema.h).
const OptionSchema<SolverOptions>& SolverOptionSchema();

/// Result of SolveGainProblem.
struct OptimizationResult {
  std::string solver;
  SolverEnding ending = SolverEnding::kFailed;
  /// The solver's own code; with restarts, every run's, in order
  /// ("ROUNDOFF_LIMITED, FTOL_REACHED").
  std::string termination;
  std::vector<double> x;  ///< where the last run ended (scaled variables)
  double objective = 0.0;  ///< f(x), scaled as the solver saw it
  int iterations = 0;      ///< solver iterations (NLopt: objective calls)
  int evaluations = 0;     ///< closed-loop evaluations
  int restarts = 0;
  int polish_steps = 0;     ///< trust-region polish runs made
  int polish_accepted = 0;  ///< of them, those that improved f
  /// The engine's first-order check at the gains of x with the epigraph
  /// variable s where their rows are just met (GainFormulation::
  /// WithTightSlack); not evaluated when x is not finite or the closed loop
  /// cannot be evaluated there.
  KktReport kkt;
  /// |s - s_tight| at x: how far the solver's epigraph variable lagged the
  /// value its gains allow (1/s or units of u_max; 0 for min_norm).
  double slack_lag = 0.0;
};

/// The traits of a design.solver name (SolverOptions::algorithm); throws
/// std::invalid_argument for a name that is not one.
SolverTraits SolverTraitsOf(const std::string& algorithm);
/// The solver as summaries name it: "ipopt", "nlopt LD_SLSQP".
std::string SolverDisplayName(const std::string& algorithm);

/// Solves `f` from f.StartingPoint() with options.algorithm, restarting
/// after solver errors (SolverOptions::max_restarts), then checks the
/// first-order conditions where it ended (OptimizationResult::kkt). Throws
/// std::invalid_argument for invalid options.
OptimizationResult SolveGainProblem(const GainFormulation& f, const SolverOptions& options);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_SOLVE_GAIN_PROBLEM_H_
