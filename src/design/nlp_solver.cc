// The solver registry: every name MakeNlpSolver accepts, one line each.
#include "design/nlp_solver.h"

#include <stdexcept>

#include "design/solver_families.h"

namespace antenna {
namespace {

struct SolverEntry {
  const char* name;
  std::unique_ptr<NlpSolver> (*make)(const std::string& name);
};

constexpr SolverEntry kSolvers[] = {
    {"LD_SLSQP", MakeNloptSolver},
    {"LD_MMA", MakeNloptSolver},
    {"LD_CCSAQ", MakeNloptSolver},
    {"AUGLAG", MakeNloptSolver},
    {"LN_COBYLA", MakeNloptSolver},
    {"LN_BOBYQA", MakeNloptSolver},
    {"ipopt", MakeIpoptSolver},
};

}  // namespace

std::vector<std::string> NlpSolverNames() {
  std::vector<std::string> names;
  for (const SolverEntry& e : kSolvers) names.emplace_back(e.name);
  return names;
}

std::unique_ptr<NlpSolver> MakeNlpSolver(const std::string& name) {
  for (const SolverEntry& e : kSolvers) {
    if (name != e.name) continue;
    std::unique_ptr<NlpSolver> solver = e.make(name);
    if (!solver) throw std::logic_error("the solver registry names '" + name + "' but its family does not make it");
    return solver;
  }
  std::string list;
  for (const SolverEntry& e : kSolvers) list += (list.empty() ? "" : ", ") + std::string(e.name);
  throw std::invalid_argument("unknown solver '" + name + "' (" + list + ")");
}

}  // namespace antenna
