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
  int Rows(const FormulationOptions&) const override { return 1; }

  bool Evaluate(const BlockInput& in, double* c, double* jac) const override {
    const FormulationMember& member = in.member;
    const double sigma = DecayBound(member, in.options, in.slack);
    const Matrix8d a = member.plant.ClosedLoopMatrix(in.gains);
    const SmoothedAbscissa s = SmoothedSpectralAbscissa(a, in.options.smoothing_epsilon_per_s, in.gradient);
    if (!s.ok) return false;
    c[0] = s.value + sigma;
    if (in.gradient && jac) {
      // A_cl is affine in g: dA_cl/dg_q = u e_q^T, u its column-0 change.
      const Vector8d u = member.plant.ClosedLoopMatrix(Vector8d::Unit(0)).col(0) -
                         member.plant.ClosedLoopMatrix(Vector8d::Zero()).col(0);
      const Vector8d d = s.gradient.transpose() * u;  // <G, u e_q^T> = (G^T u)_q
      for (int q = 0; q < 8; ++q) jac[q] = d(q);
      if (in.slack) jac[kSlackColumn] = member.weight;  // d sigma / ds = w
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
