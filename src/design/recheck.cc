#include "design/recheck.h"

#include <algorithm>

#include "design/controller_registry.h"
#include "design/formulation_registry.h"

namespace antenna {

std::optional<StructureLoop> LoopWithStates(const DesignPlant& plant, const Vector8d& gains, const Vector8d& z0,
                                            const ControllerOptions& controller) {
  if (controller.measurement_filter_rad_s == 0.0) return std::nullopt;
  const GainStructure structure = MakeControllerStructure(controller, plant.normalization_kgm2);
  StructureLoop l{structure.Loop(plant), structure.Parameters(gains), Eigen::VectorXd()};
  l.x0 = Eigen::VectorXd::Zero(l.loop.num_states());
  l.x0.head(8) = z0;
  return l;
}

MemberMeasures MeasureDesignMember(const FormulationMember& member, const Vector8d& gains,
                                   const FormulationOptions& f) {
  if (const auto l = LoopWithStates(member.plant, gains, f.initial_deviation, f.controller)) {
    return MeasureMember(l->loop, l->p, l->x0, f);
  }
  return MeasureMember(member.plant, gains, f);
}

double DesignFinePeakTorque(const FormulationMember& member, const Vector8d& gains, const FormulationOptions& f) {
  if (const auto l = LoopWithStates(member.plant, gains, f.initial_deviation, f.controller)) {
    return FinePeakTorque(l->loop, l->p, l->x0, f);
  }
  return FinePeakTorque(member.plant, gains, f);
}

ClosedLoopReport AnalyzeDesignClosedLoop(const DesignPlant& plant, const Vector8d& gains,
                                         const ControllerOptions& controller) {
  if (const auto l = LoopWithStates(plant, gains, Vector8d::Zero(), controller)) return AnalyzeClosedLoop(l->loop, l->p);
  return AnalyzeClosedLoop(plant, gains);
}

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
    measures.push_back(MeasureDesignMember(m, gains, o));
    r.constraint_violation = std::max(r.constraint_violation, ConstraintViolation(m, measures.back(), o));
  }
  r.objective = objective.Recheck(members, measures, f, gains, &r.worst_member);
  return r;
}

}  // namespace antenna
