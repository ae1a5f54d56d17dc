#ifndef ANTENNA_DESIGN_OBJECTIVE_H_
#define ANTENNA_DESIGN_OBJECTIVE_H_

// The objective of a gain formulation (design/formulation.h): a unit that
// names its method (design.method), declares its keys, its unit and its
// sense, lists the constraint blocks of its formulation (in row order), and
// evaluates f(x) with its gradient and its value in natural units for the
// re-check. An epigraph objective (max s, min s) names the block whose bound
// its variable s is (decay for max_decay, torque for min_peak_torque): that
// block then reads s on every member in the objective. An objective is
// stateless; the registry (design/formulation_registry.h) holds one of each.
// Adding one: its own file under design/objectives/ and one registry line.

#include <string>
#include <vector>

#include "design/closed_loop.h"
#include "design/constraint_block.h"
#include "design/formulation_options.h"
#include "design/member_measures.h"

namespace antenna {

enum class ObjectiveSense { kMinimize, kMaximize };

/// What an objective sees at one point (p, s).
struct ObjectiveInput {
  const FormulationOptions& options;
  const Eigen::VectorXd& parameters;  ///< p
  /// g = G p, the structure's gains on the 8 states (report units; for a
  /// structure with states, the low-frequency equivalent).
  const Vector8d& gains;
  const Eigen::MatrixXd& gain_map;    ///< G (8 x n_p)
  double slack;                       ///< s (epigraph objectives; 0 otherwise)
  double scale;                       ///< ScaleAt of the start
};

class DesignObjective {
 public:
  virtual ~DesignObjective() = default;
  /// Its registry name: the design method (design.method).
  virtual const char* name() const = 0;
  /// The unit of its natural value (the summary's objective_unit).
  virtual const char* unit() const = 0;
  /// The sense of its natural value (and of the start ranking).
  virtual ObjectiveSense sense() const = 0;
  /// The constraint blocks of its formulation by registry name, in row order.
  virtual std::vector<std::string> blocks() const = 0;
  /// The problem-file keys (in `design:`) the objective itself reads.
  virtual std::vector<std::string> keys() const { return {}; }
  /// The block whose bound is the epigraph variable s, or null: the
  /// variables are the gains only.
  virtual const char* epigraph_block() const { return nullptr; }
  /// The box of s (epigraph objectives).
  virtual double slack_lower() const { return 0.0; }
  virtual double slack_upper() const { return 0.0; }
  /// The factor that makes the solver's f O(1) at the start; 1 by default.
  virtual double ScaleAt(const FormulationOptions&, const Vector8d& /*start_gains*/) const { return 1.0; }
  /// f (minimized, times in.scale) and, if grad is not null, its gradient
  /// in (p, s): n_p + 1 entries, s last.
  virtual double Value(const ObjectiveInput& in, double* grad) const = 0;
  /// s where the rows of p are just met on the members in the objective
  /// (epigraph objectives; torque_margin per member; each member's loop).
  /// Throws where a closed loop has no eigendecomposition.
  virtual double TightSlack(const std::vector<FormulationMember>& /*members*/,
                            const std::vector<MemberLoop>& /*loops*/, const std::vector<double>& /*torque_margin*/,
                            const FormulationOptions& /*options*/, const Eigen::VectorXd& /*parameters*/) const {
    return 0.0;
  }
  /// The natural value of `gains` over the members (the re-check), from
  /// each member's measures; the member that sets it in *worst_member
  /// (left alone when none does).
  virtual double Recheck(const std::vector<FormulationMember>& members, const std::vector<MemberMeasures>& measures,
                         const FormulationOptions& options, const Vector8d& gains, int* worst_member) const = 0;
  /// The robust check: how far a member in the objective (weight > 0) falls
  /// short of the design's worst case J (dimensionless, > 0: short); a
  /// very negative number where the objective asks nothing of one member.
  virtual double RelativeShortfall(double J, const MemberMeasures& m, double weight) const = 0;
};

/// An epigraph objective (max s or min s, by its sense): f = -s or s.
class EpigraphObjective : public DesignObjective {
 public:
  double Value(const ObjectiveInput& in, double* grad) const override {
    const double sign = sense() == ObjectiveSense::kMaximize ? -1.0 : 1.0;
    if (grad) {
      const Eigen::Index np = in.parameters.size();
      for (Eigen::Index j = 0; j < np; ++j) grad[j] = 0.0;
      grad[np] = sign;
    }
    return sign * in.slack;
  }
};

}  // namespace antenna

#endif  // ANTENNA_DESIGN_OBJECTIVE_H_
