// decay: Re lambda_k + sigma <= 0 on all N closed-loop eigenvalues, as
// the coefficients of one quadratic factor per pair y_i, y_j of the shifted
// eigenvalues y = lambda + sigma (a conjugate pair, or two real eigenvalues
// adjacent in value): N/2 rows Re(y_i + y_j)/2 <= 0 and N/2 rows
// -Re(y_i y_j) <= 0 (of an odd N the most negative real eigenvalue is its
// own row Re y <= 0 among the first kind), which hold together exactly when both roots have
// Re y <= 0 (Hurwitz for the quadratic), and are smooth where a pair
// coalesces and turns real (where Re lambda itself has a square-root branch
// point); a conjugate pair no longer gives two equal rows. Each kind of row
// is sorted by value.
//
// sigma: sigma_min (min_decay_rate_per_s); w s as max_decay's epigraph; a
// constraint member's own sigma.

#include <algorithm>
#include <complex>
#include <memory>
#include <utility>

#include "design/formulation_registry.h"

namespace antenna {
namespace {

class DecayBlock final : public ConstraintBlock {
 public:
  const char* name() const override { return "decay"; }
  std::vector<std::string> keys() const override { return {"min_decay_rate_per_s"}; }
  std::vector<std::string> bound_keys() const override { return {"min_decay_rate_per_s"}; }
  bool can_be_epigraph() const override { return true; }
  int Rows(const FormulationOptions&, int loop_states) const override { return loop_states; }

  bool Evaluate(const BlockInput& in, double* c, double* jac) const override {
    const FormulationMember& member = in.member;
    const double sigma = DecayBound(member, in.options, in.slack);
    const Eigen::VectorXcd& l = in.eigen.analysis.eigenvalues;
    const int n = static_cast<int>(l.size());
    if (n != in.loop.loop.num_states()) return false;
    const int np = static_cast<int>(in.parameters.size()), columns = in.columns();
    std::vector<std::pair<int, int>> pairs;
    std::vector<int> reals;
    for (int k = 0; k < n; ++k) {
      if (l(k).imag() > 0.0) {
        int partner = -1;
        for (int j = 0; j < n; ++j) {
          if (l(j).imag() < 0.0 &&
              (partner < 0 || std::abs(l(j) - std::conj(l(k))) < std::abs(l(partner) - std::conj(l(k))))) {
            partner = j;
          }
        }
        pairs.emplace_back(k, partner);
      } else if (l(k).imag() == 0.0) {
        reals.push_back(k);
      }
    }
    std::sort(reals.begin(), reals.end(), [&](int i, int j) { return l(i).real() > l(j).real(); });
    for (size_t r = 0; r + 1 < reals.size(); r += 2) pairs.emplace_back(reals[r], reals[r + 1]);
    // Of an odd N one real eigenvalue is left (the most negative): its own
    // row Re y <= 0, among the mean rows.
    const int lone = reals.size() % 2 == 1 ? reals.back() : -1;
    // A complex eigenvalue without its conjugate (cannot happen for a real
    // matrix) would leave the factor undefined.
    if (static_cast<int>(pairs.size()) * 2 + (lone >= 0 ? 1 : 0) != n ||
        std::any_of(pairs.begin(), pairs.end(), [](const std::pair<int, int>& p) { return p.second < 0; })) {
      return false;
    }
    std::vector<BlockRow> mean_rows, product_rows;
    for (const auto& [i, j] : pairs) {
      const std::complex<double> yi = l(i) + sigma, yj = l(j) + sigma;
      BlockRow a = MakeBlockRow(0.5 * (yi + yj).real(), columns);
      BlockRow b = MakeBlockRow(-(yi * yj).real(), columns);
      for (int q = 0; q < np; ++q) {
        const std::complex<double> di = in.eigen.gradients(i, q), dj = in.eigen.gradients(j, q);
        a.gradient(q) = 0.5 * (di + dj).real();
        b.gradient(q) = -(yj * di + yi * dj).real();
      }
      if (in.slack) {  // d sigma / ds = w
        a.gradient(np) = member.weight;
        b.gradient(np) = -member.weight * (yi + yj).real();
      }
      mean_rows.push_back(std::move(a));
      product_rows.push_back(std::move(b));
    }
    if (lone >= 0) {
      BlockRow a = MakeBlockRow(l(lone).real() + sigma, columns);
      for (int q = 0; q < np; ++q) a.gradient(q) = in.eigen.gradients(lone, q).real();
      if (in.slack) a.gradient(np) = member.weight;
      mean_rows.push_back(std::move(a));
    }
    const int written = WriteSortedRows(std::move(mean_rows), c, jac, columns);
    WriteSortedRows(std::move(product_rows), c + written, jac ? jac + static_cast<size_t>(written) * columns : nullptr,
                    columns);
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

std::unique_ptr<ConstraintBlock> MakeDecayBlock() { return std::make_unique<DecayBlock>(); }

}  // namespace antenna
