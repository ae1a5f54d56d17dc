#include "sim/dop853.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/dop853_tableau.h"

namespace antenna {
namespace {

constexpr double kSafety = 0.9;  // dop853.f's FAC
constexpr double kMinFactor = 0.2;
constexpr double kMaxFactor = 10.0;

template <class S>
using Stages = std::array<S, dop853::kExtendedStages>;

// A state of x's size, zero: State{} or a vector of x.size() zeros.
inline State ZeroLike(const State&) { return State{}; }
inline DynamicState ZeroLike(const DynamicState& x) { return DynamicState(x.size(), 0.0); }

// The state size: a constant for State (the loops unroll), x.size() else.
inline constexpr int SizeOf(const State&) { return 8; }
inline int SizeOf(const DynamicState& x) { return static_cast<int>(x.size()); }

// y + h sum_{j < s} a_j K_j, the zero coefficients of the tableau skipped;
// the inner loop runs over the state's components (vectorized). `out`
// accumulates the sum first (no temporary: no allocation for a vector).
template <class S>
inline void StageState(const S& y, const Stages<S>& k, const double* a, int s, double h, S* out) {
  const int n = SizeOf(y);
  for (int i = 0; i < n; ++i) (*out)[i] = 0.0;
  for (int j = 0; j < s; ++j) {
    if (a[j] == 0.0) continue;
    const double aj = a[j];
    for (int i = 0; i < n; ++i) (*out)[i] += aj * k[j][i];
  }
  for (int i = 0; i < n; ++i) (*out)[i] = y[i] + h * (*out)[i];
}

}  // namespace

template <class S>
long IntegrateSegmentDop853(const BasicOdeSystem<S>& system, S& x,
                            std::vector<double>::const_iterator begin,
                            std::vector<double>::const_iterator end, double initial_step,
                            double rtol, double atol, int max_steps,
                            const std::function<void(const S&, double)>& observer) {
  using namespace dop853;
  const int kN = SizeOf(x);
  const double t_end = *(end - 1);
  double t = *begin;
  observer(x, t);
  auto next_output = begin + 1;
  if (next_output == end) return 0;

  // Every buffer once, of x's size.
  const S zero = ZeroLike(x);
  Stages<S> k;
  k.fill(zero);
  S y_new = zero, tmp = zero, err5 = zero, err3 = zero, f_old = zero, out = zero;
  std::array<S, 7> f;
  f.fill(zero);
  system(x, k[0], t);
  double h = std::min(initial_step, t_end - t);
  bool last_rejected = false;
  long accepted = 0;
  int steps_since_output = 0;
  while (next_output != end) {
    if (++steps_since_output > max_steps) throw Dop853NoProgress{t, false};
    // As dop853.f: a step that would leave less than 1 % of itself before
    // the end is stretched onto the end.
    const bool last = t + 1.01 * h >= t_end;
    if (last) h = t_end - t;
    if (!(h > 16 * std::numeric_limits<double>::epsilon() * std::abs(t)) && !last) {
      throw Dop853NoProgress{t, true};
    }
    // The 12 stages; K_12 = f(t + h, y_new) is the next step's K_0 (FSAL).
    for (int s = 1; s < kStages; ++s) {
      StageState(x, k, kA[s], s, h, &tmp);
      system(tmp, k[s], t + kC[s] * h);
    }
    StageState(x, k, kA[kStages], kStages, h, &y_new);  // row 12 of A is B
    system(y_new, k[kStages], t + h);
    // Error estimate (dop853.f).
    for (int i = 0; i < kN; ++i) err5[i] = err3[i] = 0.0;
    for (int j = 0; j < kStages; ++j) {
      const double w5 = kE5[j], w3 = kA[kStages][j] - kE3Minus[j];
      for (int i = 0; i < kN; ++i) {
        err5[i] += w5 * k[j][i];
        err3[i] += w3 * k[j][i];
      }
    }
    double e5 = 0.0, e3 = 0.0;
    for (int i = 0; i < kN; ++i) {
      const double sc = atol + rtol * std::max(std::abs(x[i]), std::abs(y_new[i]));
      e5 += (err5[i] / sc) * (err5[i] / sc);
      e3 += (err3[i] / sc) * (err3[i] / sc);
    }
    double err = 0.0;
    if (e5 > 0.0 || e3 > 0.0) err = std::abs(h) * e5 / std::sqrt(kN * (e5 + 0.01 * e3));
    if (!std::isfinite(err)) err = std::numeric_limits<double>::infinity();
    if (err > 1.0) {
      h *= std::max(kMinFactor, kSafety * std::pow(err, -1.0 / 8.0));
      last_rejected = true;
      continue;
    }
    // Accepted: report the output times in (t, t + h].
    const double t_new = last ? t_end : t + h;
    bool extended = false;
    f_old = k[0];
    while (next_output != end && *next_output <= t_new) {
      if (*next_output == t_new) {
        observer(y_new, t_new);
      } else {
        if (!extended) {
          // The three extra stages of the continuous extension.
          for (int s = kStages + 1; s < kExtendedStages; ++s) {
            StageState(x, k, kA[s], s, h, &tmp);
            system(tmp, k[s], t + kC[s] * h);
          }
          extended = true;
        }
        // F_0..F_6 (dop853.f's CONT), then Horner in theta and 1 - theta.
        for (int i = 0; i < kN; ++i) {
          const double dy = y_new[i] - x[i];
          f[0][i] = dy;
          f[1][i] = h * f_old[i] - dy;
          f[2][i] = 2 * dy - h * (k[kStages][i] + f_old[i]);
          for (int r = 0; r < 4; ++r) {
            double sum = 0.0;
            for (int j = 0; j < kExtendedStages; ++j) sum += kD[r][j] * k[j][i];
            f[3 + r][i] = h * sum;
          }
        }
        const double theta = (*next_output - t) / h, theta1 = 1.0 - theta;
        for (int i = 0; i < kN; ++i) {
          double v = 0.0;
          for (int r = 6; r >= 0; --r) {
            v += f[r][i];
            v *= ((6 - r) % 2 == 0) ? theta : theta1;
          }
          out[i] = x[i] + v;
        }
        observer(out, *next_output);
      }
      ++next_output;
      steps_since_output = 0;
    }
    ++accepted;
    t = t_new;
    x = y_new;
    k[0] = k[kStages];
    double factor = err == 0.0 ? kMaxFactor : std::min(kMaxFactor, kSafety * std::pow(err, -1.0 / 8.0));
    if (last_rejected) factor = std::min(1.0, factor);
    last_rejected = false;
    h *= factor;
  }
  return accepted;
}

template long IntegrateSegmentDop853<State>(const OdeSystem&, State&, std::vector<double>::const_iterator,
                                            std::vector<double>::const_iterator, double, double, double, int,
                                            const std::function<void(const State&, double)>&);
template long IntegrateSegmentDop853<DynamicState>(const DynamicOdeSystem&, DynamicState&,
                                                   std::vector<double>::const_iterator,
                                                   std::vector<double>::const_iterator, double, double, double,
                                                   int, const std::function<void(const DynamicState&, double)>&);

}  // namespace antenna
