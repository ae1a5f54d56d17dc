#include "design/torque_peaks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

namespace antenna {

bool TorquePeakOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (coarse_samples < 3 || coarse_samples > 1000001) return fail("coarse_samples: must be between 3 and 1000001");
  if (max_peaks < 1 || max_peaks > 10000) return fail("max_peaks: must be between 1 and 10000");
  if (max_newton_iterations < 1 || max_newton_iterations > 1000) {
    return fail("max_newton_iterations: must be between 1 and 1000");
  }
  if (!(time_tolerance_s > 0.0)) return fail("time_tolerance_s: must be positive");
  return true;
}

namespace {

// exp(M dt) v by its Taylor series on the vector, for the short steps
// inside one grid interval (|dt| <= h): terms until they stop changing the
// sum. A series that has not converged in 80 terms, or that loses more than
// 1e4 times the rounding (about largest term / result), is redone in 2, 4,
// ... pieces: a stiff closed loop (a real eigenvalue at -122 1/s on a 0.5 s
// grid) once gave peaks of 1e24 Nm for a stable loop. A norm bound would
// split every step: ||A_cl||_1 is about 400 here against a spectral radius
// of 7, so ||A_cl h||_1 = 19 at h = 0.05 s, yet the terms stay small.
template <int N>
Eigen::Matrix<double, N, 1> ExpTimes(const Eigen::Matrix<double, N, N>& m, double dt,
                                     const Eigen::Matrix<double, N, 1>& v) {
  constexpr double kMaxLoss = 1e4;
  for (int pieces = 1;; pieces *= 2) {
    const double step = dt / pieces;
    Eigen::Matrix<double, N, 1> sum = v;
    bool accurate = true;
    for (int p = 0; p < pieces && accurate; ++p) {
      Eigen::Matrix<double, N, 1> term = sum;
      double largest = sum.template lpNorm<Eigen::Infinity>();
      bool converged = false;
      for (int k = 1; k <= 80 && !converged; ++k) {
        term = (m * term) * (step / k);
        sum += term;
        const double size = term.template lpNorm<Eigen::Infinity>();
        largest = std::max(largest, size);
        converged = size <= 1e-17 * sum.template lpNorm<Eigen::Infinity>();
      }
      accurate = converged && largest <= kMaxLoss * sum.template lpNorm<Eigen::Infinity>();
    }
    if (accurate || pieces >= (1 << 20)) return sum;
  }
}

template <int N>
std::vector<TorquePeak> LoopTorquePeaksAtSize(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p_in,
                                              const Eigen::VectorXd& x0, double horizon, const TorquePeakOptions& o) {
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  using Row = Eigen::Matrix<double, 1, N>;
  constexpr int N2 = N == Eigen::Dynamic ? Eigen::Dynamic : 2 * N;
  using Block = Eigen::Matrix<double, N2, N2>;
  using BlockVec = Eigen::Matrix<double, N2, 1>;
  const int ns = loop.num_states();
  const int m = o.coarse_samples;
  const double h = horizon / (m - 1);
  const double s = loop.scale;
  const Eigen::PartialPivLU<Mat> e(Mat(loop.e));
  const Mat a_cl = e.solve(Mat(loop.ClosedLoopB(p_in)));
  const Mat phi = (a_cl * h).exp();
  // c^T x = u, c1^T x = u', c2^T x = u''.
  const Row c = -s * Row(loop.MeasuredGains(p_in));
  const Row c1 = c * a_cl, c2 = c1 * a_cl;
  const Vec d = e.solve(Vec(loop.b));
  const Vec z0 = x0;

  std::vector<Vec> z(m);
  std::vector<double> u(m);
  z[0] = z0;
  for (int i = 0; i < m; ++i) {
    if (i > 0) z[i] = phi * z[i - 1];
    u[i] = c * z[i];
  }
  // Candidates: local maxima of |u| on the grid, the ends included.
  std::vector<int> candidates;
  for (int i = 0; i < m; ++i) {
    const double here = std::abs(u[i]);
    const bool left = i == 0 || here >= std::abs(u[i - 1]);
    const bool right = i == m - 1 || here > std::abs(u[i + 1]);
    if (left && right && here > 0.0) candidates.push_back(i);
  }
  std::sort(candidates.begin(), candidates.end(), [&](int a, int b) { return std::abs(u[a]) > std::abs(u[b]); });
  if (static_cast<int>(candidates.size()) > o.max_peaks) candidates.resize(o.max_peaks);

  std::vector<TorquePeak> peaks;
  for (int i : candidates) {
    TorquePeak p;
    Vec zp = z[i];
    p.t_s = h * i;
    // An end is a peak of its own unless the slope points into the interval
    // (then the interior maximum next to it is found from its neighbour).
    const double slope = c1 * z[i];
    const bool stationary_inside =
        (i > 0 && i < m - 1) || (i == 0 && slope * u[i] > 0.0) || (i == m - 1 && slope * u[i] < 0.0);
    if (stationary_inside) {
      // u' changes sign in [t_lo, t_hi]: safeguarded Newton from the grid point.
      const int lo_index = std::max(i - 1, 0), hi_index = std::min(i + 1, m - 1);
      const double t_lo = h * lo_index, t_hi = h * hi_index;
      auto state_at = [&](double t) -> Vec { return ExpTimes<N>(a_cl, t - h * lo_index, z[lo_index]); };
      double lo = t_lo, hi = t_hi;
      double f_lo = c1 * z[lo_index], f_hi = c1 * z[hi_index];
      double t = p.t_s;
      if (f_lo * f_hi <= 0.0) {
        for (int k = 0; k < o.max_newton_iterations; ++k) {
          const Vec zt = state_at(t);
          const double f = c1 * zt, df = c2 * zt;
          if ((f < 0.0) == (f_lo < 0.0)) {
            lo = t;
            f_lo = f;
          } else {
            hi = t;
          }
          double next = df != 0.0 ? t - f / df : 0.5 * (lo + hi);
          if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
          const bool done = std::abs(next - t) <= o.time_tolerance_s || hi - lo <= o.time_tolerance_s;
          t = next;
          if (done) break;
        }
        zp = state_at(t);
        p.t_s = t;
        (void)f_hi;
      }
    } else {
      p.at_end = true;
    }
    p.torque_Nm = c * zp;
    peaks.push_back(p);
  }
  if (o.with_gradient && !peaks.empty()) {
    // du/dp = -s (M x)^T + (c W) M^T, W' = A_cl W - s d x^T, W(0) = 0 (the
    // derivative dx/dp = W M^T, since dA_cl/dp_l = -s d M_l), so
    // W(t) = int_0^t exp(A_cl (t - r)) Q exp(A_cl^T r) dr with Q = -s d x0^T:
    // the upper-right block of exp(B t), B = [[A_cl, Q], [0, A_cl^T]] (Van
    // Loan). Only the row c W(t) is needed: it is the right half of
    // r(t) = [c, 0] exp(B t), propagated over the grid by r_{i+1} = r_i
    // exp(B h) (one 2N x 2N exponential per call) and from the grid point
    // below a peak to the peak by the Taylor series.
    Block block = Block::Zero(2 * ns, 2 * ns);
    block.topLeftCorner(ns, ns) = a_cl;
    block.topRightCorner(ns, ns) = -s * d * z0.transpose();
    block.bottomRightCorner(ns, ns) = a_cl.transpose();
    const Block step = (block * h).exp();
    const Block block_t = block.transpose();
    std::vector<int> order(peaks.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return peaks[a].t_s < peaks[b].t_s; });
    BlockVec r = BlockVec::Zero(2 * ns);  // as a column: r^T
    r.head(ns) = c.transpose();
    int at = 0;  // r is r(h at)
    for (int k : order) {
      TorquePeak& p = peaks[k];
      const int below = std::min(static_cast<int>(std::floor(p.t_s / h)), m - 1);
      for (; at < below; ++at) r = step.transpose() * r;
      const BlockVec rp = ExpTimes<N2>(block_t, p.t_s - h * at, r);
      const Vec zp = ExpTimes<N>(a_cl, p.t_s - h * at, z[at]);
      p.gradient = -s * (loop.m * zp).transpose() + rp.tail(ns).transpose() * loop.m.transpose();
    }
  }
  // Two candidates may refine to one peak: keep the first (the larger).
  std::vector<TorquePeak> unique;
  for (const TorquePeak& p : peaks) {
    bool seen = false;
    for (const TorquePeak& q : unique) seen = seen || std::abs(p.t_s - q.t_s) <= 1e-9 * std::max(1.0, horizon);
    if (!seen) unique.push_back(p);
  }
  std::sort(unique.begin(), unique.end(),
            [](const TorquePeak& a, const TorquePeak& b) { return std::abs(a.torque_Nm) > std::abs(b.torque_Nm); });
  return unique;
}

}  // namespace

std::vector<TorquePeak> LoopTorquePeaks(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p,
                                        const Eigen::VectorXd& x0, double horizon, const TorquePeakOptions& o) {
  std::string error;
  if (!o.IsValid(&error)) throw std::invalid_argument(error);
  if (!loop.IsValid(&error)) throw std::invalid_argument(error);
  if (!(horizon > 0.0) || !std::isfinite(horizon)) throw std::invalid_argument("horizon_s: must be positive");
  if (p.size() != loop.num_parameters() || x0.size() != loop.num_states()) {
    throw std::invalid_argument("LoopTorquePeaks: p and x0 must match the loop's parameters and states");
  }
  if (loop.num_states() == 8) return LoopTorquePeaksAtSize<8>(loop, p, x0, horizon, o);
  return LoopTorquePeaksAtSize<Eigen::Dynamic>(loop, p, x0, horizon, o);
}

std::vector<TorquePeak> ClosedLoopTorquePeaks(const DesignPlant& plant, const Vector8d& g, const Vector8d& z0,
                                              double horizon, const TorquePeakOptions& o) {
  return LoopTorquePeaks(plant.StateFeedbackLoop(), g, z0, horizon, o);
}

}  // namespace antenna
