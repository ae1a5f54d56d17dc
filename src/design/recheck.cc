#include "design/recheck.h"

#include <algorithm>

#include "design/formulation_registry.h"

namespace antenna {

double ConstraintViolation(const FormulationMember& member, const MemberMeasures& measures,
                           const FormulationOptions& f) {
  const DesignObjective& objective = ObjectiveNamed(f.objective);
  const bool in_objective = member.weight > 0.0;
  const char* epigraph = objective.epigraph_block();
  double violation = 0.0;
  for (const std::string& name : FormulationBlockNames(f)) {
    const ConstraintBlock& block = ConstraintBlockNamed(name);
    if (!in_objective && !block.on_constraint_members()) continue;
    if (in_objective && epigraph && name == epigraph) continue;  // the objective, not a constraint
    violation = std::max(violation, block.Violation(measures, f, member));
  }
  const ClosedLoopReport& cl = measures.closed_loop;
  if (!cl.stable) violation = std::max(violation, -cl.slowest_decay_rate_per_s);
  return std::max(0.0, violation);
}

MembersRecheck RecheckMembers(const std::vector<FormulationMember>& members, const Vector8d& gains,
                              const FormulationOptions& f) {
  const DesignObjective& objective = ObjectiveNamed(f.objective);
  MembersRecheck r;
  std::vector<MemberMeasures> measures;
  measures.reserve(members.size());
  for (const FormulationMember& m : members) {
    FormulationOptions o = f;
    o.initial_deviation = m.initial_deviation;
    measures.push_back(MeasureMember(m.plant, gains, o));
    r.constraint_violation = std::max(r.constraint_violation, ConstraintViolation(m, measures.back(), o));
  }
  r.objective = objective.Recheck(members, measures, f, gains, &r.worst_member);
  return r;
}

}  // namespace antenna
