// bandwidth: |lambda_k| <= omega_max on every closed-loop eigenvalue (the
// natural frequency of each mode, a real eigenvalue's |lambda| included):
// a controller that pushes no pole beyond omega_max leaves the mast's
// higher modes, which the 4-DOF model does not have, out of its band
// (spillover, design/fe-model.md). One row per conjugate pair or real
// eigenvalue, (|lambda|^2 - omega_max^2) / omega_max^2 <= 0, sorted by value;
// 8 rows, unused rows -1. Not in any objective's own list: a problem file
// adds it with design.constraints: [bandwidth].

#include <cmath>
#include <complex>
#include <memory>
#include <utility>

#include "design/formulation_registry.h"

namespace antenna {
namespace {

class BandwidthBlock final : public ConstraintBlock {
 public:
  const char* name() const override { return "bandwidth"; }
  std::vector<std::string> keys() const override { return {"max_natural_frequency_rad_s"}; }
  int Rows(const FormulationOptions&, int loop_states) const override { return loop_states; }

  bool Evaluate(const BlockInput& in, double* c, double* jac) const override {
    const double w2 = in.options.max_natural_frequency_rad_s * in.options.max_natural_frequency_rad_s;
    const Eigen::VectorXcd& l = in.eigen.analysis.eigenvalues;
    std::vector<BlockRow> rows;
    for (Eigen::Index k = 0; k < l.size(); ++k) {
      if (l(k).imag() < 0.0) continue;  // its conjugate has the same row
      BlockRow r = MakeBlockRow((std::norm(l(k)) - w2) / w2, in.columns());
      for (int j = 0; j < static_cast<int>(in.parameters.size()); ++j) {  // d|lambda|^2 = 2 Re(conj(lambda) d lambda)
        r.gradient(j) = 2.0 * (std::conj(l(k)) * in.eigen.gradients(k, j)).real() / w2;
      }
      rows.push_back(std::move(r));
    }
    const int total = static_cast<int>(l.size());
    if (static_cast<int>(rows.size()) > total) return false;
    for (int row = WriteSortedRows(std::move(rows), c, jac, in.columns()); row < total; ++row) c[row] = -1.0;
    return true;
  }

  double Violation(const MemberMeasures& m, const FormulationOptions& options,
                   const FormulationMember&) const override {
    double largest = 0.0;
    for (const std::complex<double>& l : m.closed_loop.eigenvalues) largest = std::max(largest, std::abs(l));
    return largest - options.max_natural_frequency_rad_s;
  }

  double RelativeShortfall(const MemberMeasures& m, const FormulationOptions& options) const override {
    return Violation(m, options, FormulationMember{}) / options.max_natural_frequency_rad_s;
  }
};

}  // namespace

std::unique_ptr<ConstraintBlock> MakeBandwidthBlock() { return std::make_unique<BandwidthBlock>(); }

}  // namespace antenna
