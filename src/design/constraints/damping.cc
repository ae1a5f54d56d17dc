// damping: beta_min - beta_k <= 0 on the four oscillatory modes (by
// frequency; a mode that no longer oscillates counts as beta = 1), sorted
// by value. Not on constraint members. As max_damping's epigraph the bound
// is w s.

#include <algorithm>
#include <complex>
#include <memory>
#include <utility>

#include "design/formulation_registry.h"
#include "linear/eigen_analysis.h"

namespace antenna {
namespace {

class DampingBlock final : public ConstraintBlock {
 public:
  const char* name() const override { return "damping"; }
  std::vector<std::string> keys() const override { return {"min_damping_ratio"}; }
  std::vector<std::string> bound_keys() const override { return {"min_damping_ratio"}; }
  bool on_constraint_members() const override { return false; }
  bool can_be_epigraph() const override { return true; }
  // One row per oscillatory mode the loop can have (N / 2: 4 on the 4-DOF
  // plant), by ascending frequency.
  int Rows(const FormulationOptions&, int loop_states) const override { return loop_states / 2; }

  bool Evaluate(const BlockInput& in, double* c, double* jac) const override {
    const double beta_min = in.slack ? in.member.weight * *in.slack : in.options.min_damping_ratio;
    std::vector<BlockRow> rows;
    const int np = static_cast<int>(in.parameters.size());
    const int modes = Rows(in.options, in.loop.loop.num_states());
    for (int k = 0; k < modes; ++k) {
      BlockRow r = MakeBlockRow(beta_min - 1.0, in.columns());
      if (k < static_cast<int>(in.oscillatory.size())) {
        const std::complex<double> l = in.eigen.analysis.eigenvalues(in.oscillatory[k]);
        r.value = beta_min - DampingRatio(l);
        const Eigen::RowVectorXd db = DampingRatioGradient(l, in.eigen.gradients.row(in.oscillatory[k]));
        for (int j = 0; j < np; ++j) r.gradient(j) = -db(j);
      }
      if (in.slack) r.gradient(np) = in.member.weight;  // d beta_min / ds = w
      rows.push_back(std::move(r));
    }
    WriteSortedRows(std::move(rows), c, jac, in.columns());
    return true;
  }

  double Violation(const MemberMeasures& m, const FormulationOptions& options,
                   const FormulationMember&) const override {
    double v = -1.0;
    for (double beta : m.closed_loop.damping_ratios) v = std::max(v, options.min_damping_ratio - beta);
    return v;
  }

  double RelativeShortfall(const MemberMeasures& m, const FormulationOptions& options) const override {
    double least = 1.0;
    for (double beta : m.closed_loop.damping_ratios) least = std::min(least, beta);
    return (options.min_damping_ratio - least) / options.min_damping_ratio;
  }
};

}  // namespace

std::unique_ptr<ConstraintBlock> MakeDampingBlock() { return std::make_unique<DampingBlock>(); }

}  // namespace antenna
