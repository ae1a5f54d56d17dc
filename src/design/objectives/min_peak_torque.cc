// min_peak_torque: min s subject to w |u(t)| <= s u_max on every member in
// the objective (the torque block with s as its bound, s in units of
// u_max), decay to sigma_min, damping and windows: the gentlest controller
// that still meets the report's damping.

#include <algorithm>
#include <cmath>
#include <memory>

#include "design/formulation_registry.h"
#include "linear/eigen_analysis.h"

namespace antenna {
namespace {

class MinPeakTorqueObjective final : public EpigraphObjective {
 public:
  const char* name() const override { return "min_peak_torque"; }
  const char* unit() const override { return "Nm"; }
  ObjectiveSense sense() const override { return ObjectiveSense::kMinimize; }
  std::vector<std::string> blocks() const override { return {"decay", "damping", "windows", "torque"}; }
  const char* epigraph_block() const override { return "torque"; }
  // s > 0 (the torque rows take its logarithm); gains that need no torque
  // at all (z0 = 0) are at the lower bound.
  double slack_lower() const override { return 1e-6; }
  double slack_upper() const override { return 1e3; }

  // The largest weighted peak on the formulation's grid, against the
  // member's torque margin.
  double TightSlack(const std::vector<FormulationMember>& members, const std::vector<MemberLoop>& loops,
                    const std::vector<double>& torque_margin, const FormulationOptions& options,
                    const Eigen::VectorXd& p) const override {
    double worst = 0.0;
    for (size_t k = 0; k < members.size(); ++k) {
      const FormulationMember& m = members[k];
      if (m.weight == 0.0) continue;  // a constraint member: not in the objective
      // Throws where the closed loop has no eigendecomposition (the torque
      // response needs one).
      const MemberLoop& loop = loops[k];
      AnalyzeModes(loop.loop.e, loop.loop.ClosedLoopB(p));
      worst = std::max(worst, m.weight * ConstraintGridPeakTorque(loop.loop, p, loop.initial_state, options) /
                                  (options.max_torque_Nm * torque_margin[k]));
    }
    return std::max(slack_lower(), worst);
  }

  // max over the members in the objective of w peak [Nm] (fine grid); a
  // non-finite peak is the worst.
  double Recheck(const std::vector<FormulationMember>& members, const std::vector<MemberMeasures>& measures,
                 const FormulationOptions&, const Vector8d&, int* worst_member) const override {
    double value = 0.0;
    for (size_t k = 0; k < members.size(); ++k) {
      if (members[k].weight == 0.0) continue;
      const double peak = members[k].weight * measures[k].fine_peak_torque_Nm;
      if (!(peak <= value)) {
        value = peak;
        *worst_member = static_cast<int>(k);
      }
    }
    return value;
  }

  double RelativeShortfall(double J, const MemberMeasures& m, double weight) const override {
    return (weight * m.fine_peak_torque_Nm - J) / std::max(J, 1e-9);
  }
};

}  // namespace

std::unique_ptr<DesignObjective> MakeMinPeakTorqueObjective() { return std::make_unique<MinPeakTorqueObjective>(); }

}  // namespace antenna
