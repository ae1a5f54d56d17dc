// max_damping: max s subject to beta_k >= w s on the four oscillatory modes
// of every member in the objective (the damping block with s as its bound),
// every eigenvalue below -sigma_min, the frequency windows and
// |u| <= u_max: the best damping ratio the motor's limit allows, where the
// report asked a fixed 10 % (section 5.4).

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "design/formulation_registry.h"
#include "linear/eigen_analysis.h"

namespace antenna {
namespace {

class MaxDampingObjective final : public EpigraphObjective {
 public:
  const char* name() const override { return "max_damping"; }
  const char* unit() const override { return "damping ratio"; }
  ObjectiveSense sense() const override { return ObjectiveSense::kMaximize; }
  std::vector<std::string> blocks() const override { return {"decay", "damping", "windows", "torque"}; }
  const char* epigraph_block() const override { return "damping"; }
  double slack_lower() const override { return -1.0; }
  double slack_upper() const override { return 1.0; }

  // The least weighted damping ratio of the rows' modes (the first N / 2
  // oscillatory modes by frequency, 4 on the 4-DOF plant; fewer: a mode
  // that no longer oscillates counts as 1).
  double TightSlack(const std::vector<FormulationMember>& members, const std::vector<MemberLoop>& loops,
                    const std::vector<double>&, const FormulationOptions&, const Eigen::VectorXd& p) const override {
    double worst = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < members.size(); ++k) {
      const FormulationMember& m = members[k];
      const OutputFeedbackLoop& loop = loops[k].loop;
      if (m.weight == 0.0) continue;  // a constraint member: not in the objective
      const ModalAnalysis a = AnalyzeModes(loop.e, loop.ClosedLoopB(p));
      const std::vector<int> oscillatory = OscillatoryByFrequency(a);
      // The damping block's rows: one per possible oscillatory mode (N / 2).
      const size_t rows = static_cast<size_t>(loop.num_states() / 2);
      double least = oscillatory.size() < rows ? 1.0 : std::numeric_limits<double>::infinity();
      for (size_t j = 0; j < oscillatory.size() && j < rows; ++j) {
        least = std::min(least, DampingRatio(a.eigenvalues(oscillatory[j])));
      }
      worst = std::min(worst, least / m.weight);
    }
    return std::clamp(worst, slack_lower(), slack_upper());
  }

  // min over the members in the objective of the least damping ratio / w.
  double Recheck(const std::vector<FormulationMember>& members, const std::vector<MemberMeasures>& measures,
                 const FormulationOptions&, const Vector8d&, int* worst_member) const override {
    double value = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < members.size(); ++k) {
      if (members[k].weight == 0.0) continue;
      double least = 1.0;
      for (double beta : measures[k].closed_loop.damping_ratios) least = std::min(least, beta);
      if (least / members[k].weight < value) {
        value = least / members[k].weight;
        *worst_member = static_cast<int>(k);
      }
    }
    return value;
  }

  double RelativeShortfall(double J, const MemberMeasures& m, double weight) const override {
    double least = 1.0;
    for (double beta : m.closed_loop.damping_ratios) least = std::min(least, beta);
    return (J - least / weight) / std::max(std::abs(J), 1e-3);
  }
};

}  // namespace

std::unique_ptr<DesignObjective> MakeMaxDampingObjective() { return std::make_unique<MaxDampingObjective>(); }

}  // namespace antenna
