// max_decay: max s subject to Re lambda_k + w s <= 0 on every eigenvalue of
// every member in the objective (the decay block with s as its bound) and
// |u| <= u_max: the fastest guaranteed decay inside the motor's limit.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "design/formulation_registry.h"
#include "linear/eigen_analysis.h"

namespace antenna {
namespace {

class MaxDecayObjective final : public EpigraphObjective {
 public:
  const char* name() const override { return "max_decay"; }
  const char* unit() const override { return "1/s"; }
  ObjectiveSense sense() const override { return ObjectiveSense::kMaximize; }
  std::vector<std::string> blocks() const override { return {"decay", "torque"}; }
  const char* epigraph_block() const override { return "decay"; }
  double slack_lower() const override { return -10.0; }  // 1/s
  double slack_upper() const override { return 10.0; }

  // The slowest weighted decay.
  double TightSlack(const std::vector<FormulationMember>& members, const std::vector<MemberLoop>& loops,
                    const std::vector<double>&, const FormulationOptions&, const Eigen::VectorXd& p) const override {
    double worst = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < members.size(); ++k) {
      const FormulationMember& m = members[k];
      const OutputFeedbackLoop& loop = loops[k].loop;
      if (m.weight == 0.0) continue;  // a constraint member: not in the objective
      const ModalAnalysis a = AnalyzeModes(loop.e, loop.ClosedLoopB(p));
      worst = std::min(worst, (-a.eigenvalues.real()).minCoeff() / m.weight);
    }
    return worst;
  }

  // min over the members in the objective of decay / w.
  double Recheck(const std::vector<FormulationMember>& members, const std::vector<MemberMeasures>& measures,
                 const FormulationOptions&, const Vector8d&, int* worst_member) const override {
    return WorstWeightedDecay(members, measures, worst_member);
  }

  double RelativeShortfall(double J, const MemberMeasures& m, double weight) const override {
    return DecayObjectiveShortfall(J, m, weight);
  }
};

}  // namespace

std::unique_ptr<DesignObjective> MakeMaxDecayObjective() { return std::make_unique<MaxDecayObjective>(); }

}  // namespace antenna
