#ifndef ANTENNA_DESIGN_IPOPT_ADAPTER_H_
#define ANTENNA_DESIGN_IPOPT_ADAPTER_H_

// Ipopt on a GainFormulation through its TNLP interface: exact first
// derivatives (dense Jacobian), limited-memory Hessian, gradient-based
// scaling, the time and iteration budget of SolverOptions. One run from x0.
// Not safe to call from two threads at once (MUMPS).

#include <vector>

#include "design/solve_gain_problem.h"

namespace antenna {

OptimizationResult SolveWithIpopt(const GainFormulation& f, const std::vector<double>& x0,
                                  const SolverOptions& options);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_IPOPT_ADAPTER_H_
