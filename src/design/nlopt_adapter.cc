// NLopt on a GainFormulation, through NlpSolver (design/nlp_solver.h).
#include "design/nlopt_adapter.h"

#include <stdexcept>

#include "design/nlp_solver.h"

namespace antenna {

bool IsKnownNloptAlgorithm(const std::string& name) {
  for (const char* known : {"LD_SLSQP", "LD_MMA", "LD_CCSAQ", "LN_COBYLA", "AUGLAG"})
    if (name == known) return true;
  return false;
}

OptimizationResult SolveWithNlopt(const GainFormulation& f, const std::vector<double>& x0,
                                  const SolverOptions& options) {
  if (!IsKnownNloptAlgorithm(options.algorithm)) {
    throw std::invalid_argument("unknown NLopt algorithm '" + options.algorithm +
                                "' (LD_SLSQP, LD_MMA, LD_CCSAQ, LN_COBYLA, AUGLAG)");
  }
  const int n = f.num_variables(), m = f.num_constraints();
  if (static_cast<int>(x0.size()) != n) throw std::invalid_argument("SolveWithNlopt: x0 has the wrong size");
  FormulationWorkspace workspace;
  NlpProblem problem;
  problem.variables = n;
  problem.lower = f.LowerBounds();
  problem.upper = f.UpperBounds();
  problem.objective = [&f](const double* x, double* grad) { return f.Objective(x, grad); };
  problem.inequalities = m;
  problem.constraints = [&f, &workspace](const double* x, double* c, double* jac) {
    f.Constraints(x, c, jac, &workspace);
  };
  NlpOptions o;
  o.xtol_rel = options.relative_tolerance;
  o.ftol_rel = options.relative_tolerance;
  o.max_evaluations = options.max_evaluations;
  o.max_time_s = options.max_time_s;
  o.constraint_tolerance = 1e-9;
  // Derivative-free methods: start with steps of 10 % of the scaled variables.
  o.initial_step.assign(static_cast<size_t>(n), 0.1);
  o.control = options.control;
  o.progress_what = "optimizing (" + options.algorithm + ")";
  const NlpResult solved = MakeNlpSolver(options.algorithm)->Solve(problem, x0, o);
  OptimizationResult r;
  r.solver = SolverDisplayName(options.algorithm);
  r.x = solved.x;
  r.termination = solved.termination;
  r.ending = solved.ending;
  r.objective = solved.objective;
  r.iterations = solved.evaluations;
  r.evaluations = workspace.evaluations;
  return r;
}

}  // namespace antenna
