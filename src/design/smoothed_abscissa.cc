#include "design/smoothed_abscissa.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace antenna {
namespace {

// The Lyapunov operator of M = A - s I in Kronecker form:
// vec(M^T P + P M) = (I (x) M^T + M^T (x) I) vec(P), column-major vec.
Eigen::MatrixXd LyapunovOperator(const Eigen::MatrixXd& m) {
  const Eigen::Index n = m.rows();
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index j = 0; j < n; ++j) {      // column j of P
    for (Eigen::Index i = 0; i < n; ++i) {    // row i of P
      const Eigen::Index row = j * n + i;
      for (Eigen::Index l = 0; l < n; ++l) {
        k(row, j * n + l) += m(l, i);  // (M^T P)_ij = sum_l M_li P_lj
        k(row, l * n + i) += m(l, j);  // (P M)_ij = sum_l P_il M_lj
      }
    }
  }
  return k;
}

Eigen::MatrixXd Unvec(const Eigen::VectorXd& v, Eigen::Index n) {
  return Eigen::Map<const Eigen::MatrixXd>(v.data(), n, n);
}

}  // namespace

SmoothedAbscissa SmoothedSpectralAbscissa(const Eigen::MatrixXd& a, double epsilon, bool with_gradient) {
  if (a.rows() != a.cols() || a.rows() < 1) throw std::invalid_argument("smoothed abscissa: A must be square");
  if (!(epsilon > 0.0 && epsilon <= 1e6)) throw std::invalid_argument("smoothed abscissa: epsilon must be in (0, 1e6]");
  SmoothedAbscissa r;
  if (!a.allFinite()) return r;
  const Eigen::Index n = a.rows();
  r.abscissa = Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues().real().maxCoeff();
  const Eigen::VectorXd minus_identity = -Eigen::VectorXd::Map(Eigen::MatrixXd::Identity(n, n).eval().data(), n * n);
  const double target = -std::log(epsilon);  // log trace P = log(1 / epsilon)
  // h(s) = log trace P(s) - log(1/epsilon): +infinity at alpha, decreasing.
  struct Eval {
    bool ok;
    double h, dh;
    Eigen::MatrixXd p, q;
  };
  const auto evaluate = [&](double s, bool dual) {
    Eval e{false, 0.0, 0.0, {}, {}};
    const Eigen::MatrixXd m = a - s * Eigen::MatrixXd::Identity(n, n);
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(LyapunovOperator(m));
    e.p = Unvec(lu.solve(minus_identity), n);
    const double trace = e.p.trace();
    if (!std::isfinite(trace) || !(trace > 0.0)) return e;
    e.h = std::log(trace) - target;
    if (dual) {
      e.q = Unvec(lu.transpose().solve(minus_identity), n);  // M Q + Q M^T = -I
      e.dh = -2.0 * (e.p * e.q).trace() / trace;               // d trace P / ds = -2 trace(P Q)
    }
    e.ok = std::isfinite(e.h);
    return e;
  };
  // Bracket: lo just above alpha (h > 0), hi where h < 0.
  const double scale = std::max(1.0, a.cwiseAbs().maxCoeff());
  double lo = r.abscissa + 1e-12 * scale, hi = r.abscissa + 1e-3 * scale;
  Eval e = evaluate(hi, false);
  for (int k = 0; k < 200 && e.ok && e.h > 0.0; ++k) {
    lo = hi;
    hi = r.abscissa + 2.0 * (hi - r.abscissa);
    e = evaluate(hi, false);
  }
  if (!e.ok || e.h > 0.0) return r;
  // Newton on h (convex and decreasing in s), kept inside [lo, hi]; done
  // when the step is below 1e-15 relative or the bracket closes. (h itself
  // is known only to the Lyapunov solve's rounding, about cond * 1e-16:
  // 4e-8 on the consistent closed loops, so |h| is no stopping test.)
  double s = hi;
  bool converged = false;
  for (int it = 0; it < 200 && !converged; ++it) {
    ++r.iterations;
    e = evaluate(s, true);
    if (!e.ok) {  // too near alpha to evaluate: move up
      lo = s;
      s = 0.5 * (lo + hi);
      continue;
    }
    if (e.h == 0.0) break;
    (e.h > 0.0 ? lo : hi) = s;
    const double newton = s - e.h / e.dh;
    const double next = newton > lo && newton < hi ? newton : 0.5 * (lo + hi);
    const double tolerance = 1e-15 * std::max(1.0, std::abs(s));
    converged = std::abs(next - s) <= tolerance || hi - lo <= tolerance;
    s = next;
  }
  if (!converged && e.h != 0.0) return r;
  e = evaluate(s, with_gradient);
  if (!e.ok) return r;
  r.value = s;
  if (with_gradient) {
    const Eigen::MatrixXd pq = e.p * e.q;
    r.gradient = pq / pq.trace();  // d s / dA = P Q / trace(P Q)
  }
  r.ok = true;
  return r;
}

}  // namespace antenna
