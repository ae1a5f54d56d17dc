#include "design/solve_gain_problem.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "design/ipopt_adapter.h"
#include "design/nlopt_adapter.h"

namespace antenna {

bool SolverOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (algorithm != "ipopt" && !IsKnownNloptAlgorithm(algorithm)) {
    return fail("solver: unknown algorithm '" + algorithm + "' (LD_SLSQP, LD_MMA, LD_CCSAQ, LN_COBYLA, AUGLAG, ipopt)");
  }
  if (!(relative_tolerance >= 1e-15 && relative_tolerance <= 0.1)) return fail("solver_tolerance: must be in [1e-15, 0.1]");
  if (max_evaluations < 1 || max_evaluations > kMaxEvaluations) return fail("max_evaluations: must be between 1 and 1000000");
  if (!(max_time_s > 0.0 && max_time_s <= 1e5)) return fail("max_time_s: must be in (0, 1e5] s");
  if (max_restarts < 0 || max_restarts > 10) return fail("max_restarts: must be between 0 and 10");
  return true;
}

SolverTraits SolverTraitsOf(const std::string& algorithm) {
  // Ipopt's linear solver (MUMPS) is not safe in several threads at once;
  // it takes equality rows. The NLopt algorithms' traits are their solver's.
  if (algorithm == "ipopt") return {false, false, true};
  if (!IsKnownNloptAlgorithm(algorithm)) throw std::invalid_argument("solver: unknown algorithm '" + algorithm + "'");
  return MakeNlpSolver(algorithm)->traits();
}

std::string SolverDisplayName(const std::string& algorithm) {
  return algorithm == "ipopt" ? algorithm : "nlopt " + algorithm;
}

OptimizationResult SolveGainProblem(const GainFormulation& f, const SolverOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const auto started = std::chrono::steady_clock::now();
  const auto run = [&](const std::vector<double>& x0, const SolverOptions& o) {
    return o.algorithm == "ipopt" ? SolveWithIpopt(f, x0, o) : SolveWithNlopt(f, x0, o);
  };
  OptimizationResult total = run(f.StartingPoint(), options);
  // Restart after a solver error, from where it ended, while it moves and
  // the budget lasts. A quasi-Newton method whose line search failed at a
  // kink often converges from there with a fresh Hessian approximation.
  for (int k = 0; k < options.max_restarts && total.ending == SolverEnding::kFailed; ++k) {
    const std::vector<double>& from = total.x;
    bool finite = true;
    for (double v : from) finite = finite && std::isfinite(v);
    if (!finite) break;
    SolverOptions o = options;
    o.max_evaluations = options.max_evaluations - total.iterations;
    o.max_time_s = options.max_time_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (o.max_evaluations < 1 || !(o.max_time_s > 0.0)) break;
    if (options.control && options.control->TimeUp()) break;
    const OptimizationResult next = run(from, o);
    bool moved = false;
    for (size_t i = 0; i < from.size(); ++i) {
      if (std::abs(next.x[i] - from[i]) > 1e-12 * std::max(1.0, std::abs(from[i]))) moved = true;
    }
    total.termination += ", " + next.termination;
    total.iterations += next.iterations;
    total.evaluations += next.evaluations;
    ++total.restarts;
    total.ending = next.ending;
    total.x = next.x;
    total.objective = next.objective;
    if (!moved) break;  // the restart stayed where the last run ended
  }
  return total;
}

}  // namespace antenna
