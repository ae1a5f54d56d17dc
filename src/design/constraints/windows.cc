// windows: omega_min,k - omega_k <= 0 and omega_k - omega_max,k <= 0 on the
// damped frequency of the k-th oscillatory mode by frequency (8 rows; a side
// without a window is -1; a mode that no longer oscillates misses a lower
// window by its whole width). Not on constraint members.

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>

#include "design/formulation_registry.h"

namespace antenna {
namespace {

constexpr int kModes = 4;

class WindowsBlock final : public ConstraintBlock {
 public:
  const char* name() const override { return "windows"; }
  std::vector<std::string> keys() const override { return {"omega_windows_rad_s"}; }
  bool on_constraint_members() const override { return false; }
  int Rows(const FormulationOptions&, int) const override { return 2 * kModes; }

  bool Evaluate(const BlockInput& in, double* c, double* jac) const override {
    int row = 0;
    for (int k = 0; k < kModes; ++k) {
      const bool has = k < static_cast<int>(in.oscillatory.size());
      const std::complex<double> l = has ? in.eigen.analysis.eigenvalues(in.oscillatory[k]) : 0.0;
      const double lo = in.options.omega_min_rad_s[k], hi = in.options.omega_max_rad_s[k];
      for (int side = 0; side < 2; ++side, ++row) {
        const bool active = has && (side == 0 ? lo > 0.0 : std::isfinite(hi));
        if (!active) {
          c[row] = has || side == 1 || lo == 0.0 ? -1.0 : lo;  // a lost mode misses its window
          continue;
        }
        const double sign = side == 0 ? -1.0 : 1.0;
        c[row] = side == 0 ? lo - l.imag() : l.imag() - hi;
        if (jac) {
          for (int j = 0; j < static_cast<int>(in.parameters.size()); ++j) {
            jac[static_cast<size_t>(row) * in.columns() + j] = sign * in.eigen.gradients(in.oscillatory[k], j).imag();
          }
        }
      }
    }
    return true;
  }

  double Violation(const MemberMeasures& m, const FormulationOptions& options,
                   const FormulationMember&) const override {
    // Mode k as the rows take it (OscillatoryByFrequency); a window whose
    // mode is missing (it turned real) misses its lower bound by all of it,
    // as its row does.
    double v = -1.0;
    const std::vector<double>& omega = m.closed_loop.oscillatory_omega_rad_s;
    for (size_t k = 0; k < kModes; ++k) {
      const double w = k < omega.size() ? omega[k] : 0.0;
      v = std::max(v, options.omega_min_rad_s[k] - w);
      if (std::isfinite(options.omega_max_rad_s[k])) v = std::max(v, w - options.omega_max_rad_s[k]);
    }
    return v;
  }

  double RelativeShortfall(const MemberMeasures& m, const FormulationOptions& options) const override {
    double s = -std::numeric_limits<double>::infinity();
    const std::vector<double>& omega = m.closed_loop.oscillatory_omega_rad_s;
    for (size_t k = 0; k < kModes; ++k) {
      const double w = k < omega.size() ? omega[k] : 0.0, lo = options.omega_min_rad_s[k], hi = options.omega_max_rad_s[k];
      if (lo > 0.0) s = std::max(s, (lo - w) / lo);
      if (std::isfinite(hi)) s = std::max(s, (w - hi) / hi);
    }
    return s;
  }
};

}  // namespace

std::unique_ptr<ConstraintBlock> MakeWindowsBlock() { return std::make_unique<WindowsBlock>(); }

}  // namespace antenna
