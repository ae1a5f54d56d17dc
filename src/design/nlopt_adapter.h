#ifndef ANTENNA_DESIGN_NLOPT_ADAPTER_H_
#define ANTENNA_DESIGN_NLOPT_ADAPTER_H_

// NLopt on a GainFormulation: one run from x0 (no restarts; those are
// SolveGainProblem's). LD_SLSQP, LD_MMA, LD_CCSAQ, LN_COBYLA, and AUGLAG
// (LD_AUGLAG with LD_MMA inside). MMA and CCSAQ solve their dual
// subproblem with at most kDualMaxEvaluations evaluations.

#include <vector>

#include "design/solve_gain_problem.h"

namespace antenna {

/// Cap on NLopt's inner dual iterations of MMA/CCSAQ (its default, 100000,
/// spends seconds on one subproblem near a kink of the constraints).
inline constexpr int kDualMaxEvaluations = 1000;

/// Throws std::invalid_argument for an unknown algorithm name.
OptimizationResult SolveWithNlopt(const GainFormulation& f, const std::vector<double>& x0,
                                  const SolverOptions& options);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_NLOPT_ADAPTER_H_
