// max_smoothed_decay: max s subject to alpha_eps(A_cl) + w s <= 0 on every
// member in the objective (the smoothed_decay block with s as its bound)
// and |u| <= u_max. alpha_eps (design/smoothed_abscissa.h) is a smooth upper
// bound of the spectral abscissa, so s is a guaranteed decay rate and the
// problem is smooth where max_decay's is not (its optimum sits at nearly
// coalesced, ill-conditioned eigenvalues: design/gain-design.md). Its
// natural value, like max_decay's, is the true slowest decay rate.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "design/formulation_registry.h"
#include "design/smoothed_abscissa.h"

namespace antenna {
namespace {

class MaxSmoothedDecayObjective final : public EpigraphObjective {
 public:
  const char* name() const override { return "max_smoothed_decay"; }
  const char* unit() const override { return "1/s"; }
  ObjectiveSense sense() const override { return ObjectiveSense::kMaximize; }
  std::vector<std::string> blocks() const override { return {"smoothed_decay", "torque"}; }
  const char* epigraph_block() const override { return "smoothed_decay"; }
  double slack_lower() const override { return -10.0; }  // 1/s
  double slack_upper() const override { return 10.0; }

  // The slowest weighted smoothed decay -alpha_eps / w.
  double TightSlack(const std::vector<FormulationMember>& members, const std::vector<MemberLoop>& loops,
                    const std::vector<double>&, const FormulationOptions& options, const Eigen::VectorXd& p) const override {
    double worst = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < members.size(); ++k) {
      const FormulationMember& m = members[k];
      const OutputFeedbackLoop& loop = loops[k].loop;
      if (m.weight == 0.0) continue;
      const SmoothedAbscissa s =
          SmoothedSpectralAbscissa(loop.ClosedLoopMatrix(p), options.smoothing_epsilon_per_s, false);
      if (!s.ok) throw std::runtime_error("the smoothed abscissa of the closed loop cannot be evaluated");
      worst = std::min(worst, -s.value / m.weight);
    }
    return worst;
  }

  double Recheck(const std::vector<FormulationMember>& members, const std::vector<MemberMeasures>& measures,
                 const FormulationOptions&, const Vector8d&, int* worst_member) const override {
    return WorstWeightedDecay(members, measures, worst_member);
  }

  double RelativeShortfall(double J, const MemberMeasures& m, double weight) const override {
    return DecayObjectiveShortfall(J, m, weight);
  }
};

}  // namespace

std::unique_ptr<DesignObjective> MakeMaxSmoothedDecayObjective() {
  return std::make_unique<MaxSmoothedDecayObjective>();
}

}  // namespace antenna
