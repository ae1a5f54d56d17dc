// torque: |u(t)| <= U on [0, T] for the linear closed-loop torque from the
// member's post-maneuver state, U = u_max (times the member's margin), or
// s u_max / w as min_peak_torque's epigraph. Three forms (torque_constraint):
//   local_reduction  log(|u(t_k*)| / u_max) - log(U / u_max) <= 0 at the
//                    local maxima of |u| (design/torque_peaks.h), at most
//                    max_peaks rows, largest first, unused rows -1;
//   sampled          (+-u(t_i) - U) / u_max <= 0 at every sample;
//   aggregated       one Kreisselmeier-Steinhauser row over the peaks.
// In logarithms a closed loop that grows like exp(sigma t) gives rows of
// size sigma T instead of exp(sigma T), with a gradient that still points
// back.

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "design/closed_loop_response.h"
#include "design/formulation_registry.h"
#include "design/torque_peaks.h"

namespace antenna {
namespace {

class TorqueBlock final : public ConstraintBlock {
 public:
  const char* name() const override { return "torque"; }
  std::vector<std::string> keys() const override {
    return {"max_torque_Nm", "horizon_s", "samples", "torque_constraint", "max_peaks", "aggregation_rho"};
  }
  // u_max stays the unit of s (and the limit of the constraint members).
  bool can_be_epigraph() const override { return true; }
  int Rows(const FormulationOptions& o, int) const override {
    return o.torque_constraint == TorqueConstraint::kSampled      ? 2 * o.samples
           : o.torque_constraint == TorqueConstraint::kAggregated ? 1
                                                                  : o.max_peaks;
  }

  bool Evaluate(const BlockInput& in, double* c, double* jac) const override {
    const FormulationOptions& options = in.options;
    const FormulationMember& member = in.member;
    const int rows_total = Rows(options, in.loop.loop.num_states());
    const int np = static_cast<int>(in.parameters.size()), columns = in.columns();
    const double scale = 1.0 / options.max_torque_Nm;
    const double bound = in.slack ? *in.slack * in.torque_margin / member.weight : in.torque_margin;
    if (options.torque_constraint != TorqueConstraint::kSampled) {
      TorquePeakOptions o;
      o.coarse_samples = options.samples;
      o.max_peaks = options.max_peaks;
      o.with_gradient = in.gradient;
      const std::vector<TorquePeak> peaks =
          LoopTorquePeaks(in.loop.loop, in.parameters, in.loop.initial_state, options.horizon_s, o);
      std::vector<BlockRow> rows;  // p_k = log(|u_k| / u_max) - log(U / u_max), largest first
      for (const TorquePeak& p : peaks) {
        if (!std::isfinite(p.torque_Nm) || !p.gradient.allFinite()) return false;
        const double magnitude = std::max(std::abs(p.torque_Nm), 1e-12 * options.max_torque_Nm);
        const double sign = p.torque_Nm >= 0.0 ? 1.0 : -1.0;
        BlockRow r = MakeBlockRow(std::log(scale * magnitude) - std::log(bound), columns);
        if (in.gradient) {
          for (int j = 0; j < np; ++j) r.gradient(j) = sign * p.gradient(j) / magnitude;
          if (in.slack) r.gradient(np) = -1.0 / *in.slack;
        }
        rows.push_back(std::move(r));
      }
      if (options.torque_constraint == TorqueConstraint::kAggregated) {
        // KS over the p_k: weights w_k = exp(rho (p_k - max p)) / sum,
        // gradient sum w_k dp_k; no peak: the row -1.
        BlockRow ks = MakeBlockRow(-1.0, columns);
        if (!rows.empty()) {
          const double top = rows.front().value, rho = options.aggregation_rho;
          double sum = 0.0;
          for (const BlockRow& r : rows) sum += std::exp(rho * (r.value - top));
          ks.value = top + std::log(sum) / rho;
          for (const BlockRow& r : rows) ks.gradient += std::exp(rho * (r.value - top)) / sum * r.gradient;
        }
        rows.clear();
        rows.push_back(std::move(ks));
      }
      // Already in order (|u| largest first); unused peak rows -1.
      for (int row = WriteSortedRows(std::move(rows), c, jac, columns); row < rows_total; ++row) c[row] = -1.0;
      return true;
    }
    // Torque samples: (+-u_i - U) / u_max <= 0.
    const TorqueSamples u = LoopTorque(in.loop.loop, in.parameters, in.loop.initial_state, options.horizon_s,
                                       options.samples, in.gradient);
    for (int i = 0; i < options.samples; ++i) {
      if (!std::isfinite(u.torque_Nm[i]) || (in.gradient && !u.gradient[i].allFinite())) return false;
    }
    int row = 0;
    for (int i = 0; i < options.samples; ++i) {
      for (int sign : {1, -1}) {
        c[row] = std::min(1e3, scale * sign * u.torque_Nm[i] - bound);
        if (in.gradient && jac) {
          for (int j = 0; j < np; ++j) jac[static_cast<size_t>(row) * columns + j] = scale * sign * u.gradient[i](j);
          if (in.slack) jac[static_cast<size_t>(row) * columns + np] = -in.torque_margin / member.weight;
        }
        ++row;
      }
    }
    return true;
  }

  double Violation(const MemberMeasures& m, const FormulationOptions& options,
                   const FormulationMember&) const override {
    return m.fine_peak_torque_Nm - options.max_torque_Nm;
  }

  double RelativeShortfall(const MemberMeasures& m, const FormulationOptions& options) const override {
    return (m.fine_peak_torque_Nm - options.max_torque_Nm) / options.max_torque_Nm;
  }
};

}  // namespace

std::unique_ptr<ConstraintBlock> MakeTorqueBlock() { return std::make_unique<TorqueBlock>(); }

}  // namespace antenna
