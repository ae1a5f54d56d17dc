#ifndef ANTENNA_DESIGN_RECHECK_H_
#define ANTENNA_DESIGN_RECHECK_H_

// The re-check of a designed gain vector: its constraints recomputed from
// scratch on a finer grid (design/member_measures.h), never taken from a
// solver, each by its own block (ConstraintBlock::Violation) and the
// objective by its own unit (DesignObjective::Recheck). The design job
// calls it for every start and for the design.

#include <optional>
#include <vector>

#include "design/closed_loop.h"
#include "design/formulation_options.h"
#include "design/member_measures.h"
#include "design/output_feedback.h"

namespace antenna {

/// The loop of a controller with states (a roll-off, ControllerOptions::
/// measurement_filter_rad_s > 0) closed around `plant` at `gains` (the
/// structure's parameters p = Parameters(gains)), from (z0, 0): the
/// controller's states start at 0 when the loop closes (MemberLoop). Null
/// for a structure without states, which the 4-DOF routines take at the
/// gains directly (the same loop; the goldens to the last bit).
struct StructureLoop {
  OutputFeedbackLoop loop;
  Eigen::VectorXd p;
  Eigen::VectorXd x0;
};
std::optional<StructureLoop> LoopWithStates(const DesignPlant& plant, const Vector8d& gains, const Vector8d& z0,
                                            const ControllerOptions& controller);
/// The re-check's measures of one member with the formulation's structure:
/// on LoopWithStates where it has states, else MeasureMember(plant, ...).
MemberMeasures MeasureDesignMember(const FormulationMember& member, const Vector8d& gains,
                                   const FormulationOptions& f);
/// FinePeakTorque of one member with the formulation's structure, the same way.
double DesignFinePeakTorque(const FormulationMember& member, const Vector8d& gains, const FormulationOptions& f);
/// The closed loop of the design with its structure: 8 + n_k eigenvalues
/// with a roll-off.
ClosedLoopReport AnalyzeDesignClosedLoop(const DesignPlant& plant, const Vector8d& gains,
                                         const ControllerOptions& controller);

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
