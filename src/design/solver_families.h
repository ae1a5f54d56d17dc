#ifndef ANTENNA_DESIGN_SOLVER_FAMILIES_H_
#define ANTENNA_DESIGN_SOLVER_FAMILIES_H_

// The solver families behind MakeNlpSolver (design/nlp_solver.cc holds the
// registry: one line per solver name). Not for callers: they use
// MakeNlpSolver.

#include <memory>
#include <string>

#include "design/nlp_solver.h"

namespace antenna {

/// NLopt's algorithm `name` (design/nlopt_solver.cc); null for a name that
/// is not one of its table.
std::unique_ptr<NlpSolver> MakeNloptSolver(const std::string& name);
/// Ipopt (design/ipopt_solver.cc).
std::unique_ptr<NlpSolver> MakeIpoptSolver(const std::string& name);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_SOLVER_FAMILIES_H_
