// smoothed_decay: one row, alpha_eps(A_cl(g)) + sigma <= 0, with alpha_eps
// the smoothed spectral abscissa of the closed loop (design/
// smoothed_abscissa.h; trace P = 1 / smoothing_epsilon_per_s). alpha_eps
// lies above max Re lambda, so the row implies Re lambda_k + sigma <= 0 on
// every eigenvalue; unlike the decay block's rows it is smooth where
// eigenvalues coalesce into a defective multiple eigenvalue.
//
// sigma: min_decay_rate_per_s; w s as max_smoothed_decay's epigraph; a
// constraint member's own sigma.

#include <algorithm>
#include <cmath>
#include <memory>

#include "design/formulation_registry.h"
#include "design/smoothed_abscissa.h"

namespace antenna {
namespace {

class SmoothedDecayBlock final : public ConstraintBlock {
 public:
  const char* name() const override { return "smoothed_decay"; }
  std::vector<std::string> keys() const override { return {"min_decay_rate_per_s", "smoothing_epsilon_per_s"}; }
  std::vector<std::string> bound_keys() const override { return {"min_decay_rate_per_s"}; }
  bool can_be_epigraph() const override { return true; }
  int Rows(const FormulationOptions&, int) const override { return 1; }

  bool Evaluate(const BlockInput& in, double* c, double* jac) const override {
    const FormulationMember& member = in.member;
    const double sigma = DecayBound(member, in.options, in.slack);
    const OutputFeedbackLoop& loop = in.loop.loop;
    const SmoothedAbscissa s =
        SmoothedSpectralAbscissa(loop.ClosedLoopMatrix(in.parameters), in.options.smoothing_epsilon_per_s, in.gradient);
    if (!s.ok) return false;
    c[0] = s.value + sigma;
    if (in.gradient && jac) {
      // dA_cl/dp_q = -s_n d M_q (d = E^-1 b, s_n the loop's normalisation):
      // <G, -s_n d M_q> = -s_n (G^T d) . M_q.
      const Eigen::RowVectorXd dp = -loop.scale * (s.gradient.transpose() * loop.InputResponse()).transpose() *
                                    loop.m.transpose();
      for (int q = 0; q < static_cast<int>(in.parameters.size()); ++q) jac[q] = dp(q);
      if (in.slack) jac[in.slack_column()] = member.weight;  // d sigma / ds = w
    }
    return true;
  }

  double Violation(const MemberMeasures& m, const FormulationOptions& options,
                   const FormulationMember& member) const override {
    return DecayViolation(m, options, member);
  }

  double RelativeShortfall(const MemberMeasures& m, const FormulationOptions& options) const override {
    return DecayRelativeShortfall(m, options);
  }
};

}  // namespace

std::unique_ptr<ConstraintBlock> MakeSmoothedDecayBlock() { return std::make_unique<SmoothedDecayBlock>(); }

}  // namespace antenna
