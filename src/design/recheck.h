#ifndef ANTENNA_DESIGN_RECHECK_H_
#define ANTENNA_DESIGN_RECHECK_H_

// The re-check of a designed gain vector: its constraints recomputed from
// scratch on a finer grid (design/member_measures.h), never taken from a
// solver, each by its own block (ConstraintBlock::Violation) and the
// objective by its own unit (DesignObjective::Recheck). The design job
// calls it for every start and for the design.

#include <vector>

#include "design/closed_loop.h"
#include "design/formulation_options.h"
#include "design/member_measures.h"

namespace antenna {

/// The largest violation of the formulation's blocks at one member, each in
/// its natural unit (Nm, 1/s, rad/s, damping ratio), and the instability
/// -slowest decay [1/s]; the epigraph block of a member in the objective is
/// its objective, not a constraint. A constraint member (weight 0) carries
/// only the blocks that hold on constraint members (its sigma and u_max).
/// 0 when every constraint holds.
double ConstraintViolation(const FormulationMember& member, const MemberMeasures& measures,
                           const FormulationOptions& f);

/// The re-check of a (multi-model) design: the objective in natural units of
/// the worst member (max_decay: min over members of decay / w; the peak
/// torque: max of w peak [Nm]; min_norm: 1/2 (g - g_ref)^T W (g - g_ref)) and
/// the largest ConstraintViolation over the members, each from its own
/// initial state. A constraint member (weight 0) is not in the objective.
/// Throws std::runtime_error where a member's closed loop has no
/// eigendecomposition, std::invalid_argument for an unknown objective.
struct MembersRecheck {
  double objective = 0.0;
  double constraint_violation = 0.0;
  int worst_member = 0;  ///< the member that sets the objective (epigraph objectives)
};
MembersRecheck RecheckMembers(const std::vector<FormulationMember>& members, const Vector8d& gains,
                              const FormulationOptions& f);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_RECHECK_H_
