#include "sim/dop853.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/dop853_tableau.h"

namespace antenna {
namespace {

constexpr int kN = 8;            // state size
constexpr double kSafety = 0.9;  // dop853.f's FAC
constexpr double kMinFactor = 0.2;
constexpr double kMaxFactor = 10.0;

using Stages = std::array<State, dop853::kExtendedStages>;

// y + h sum_{j < s} a_j K_j, the zero coefficients of the tableau skipped;
// the inner loop runs over the state's components (vectorized).
inline void StageState(const State& y, const Stages& k, const double* a, int s, double h, State* out) {
  State sum{};
  for (int j = 0; j < s; ++j) {
    if (a[j] == 0.0) continue;
    const double aj = a[j];
    for (int i = 0; i < kN; ++i) sum[i] += aj * k[j][i];
  }
  for (int i = 0; i < kN; ++i) (*out)[i] = y[i] + h * sum[i];
}

}  // namespace

long IntegrateSegmentDop853(const OdeSystem& system, State& x,
                            std::vector<double>::const_iterator begin,
                            std::vector<double>::const_iterator end, double initial_step,
                            double rtol, double atol, int max_steps,
                            const std::function<void(const State&, double)>& observer) {
  using namespace dop853;
  const double t_end = *(end - 1);
  double t = *begin;
  observer(x, t);
  auto next_output = begin + 1;
  if (next_output == end) return 0;

  Stages k;
  system(x, k[0], t);
  double h = std::min(initial_step, t_end - t);
  bool last_rejected = false;
  long accepted = 0;
  int steps_since_output = 0;
  State y_new, tmp;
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
    State err5{}, err3{};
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
    State f_old = k[0];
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
        std::array<State, 7> f;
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
        State out;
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

}  // namespace antenna
