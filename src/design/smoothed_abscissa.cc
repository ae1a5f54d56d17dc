#include "design/smoothed_abscissa.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>


// LAPACK's real Schur factorisation and SLICOT's Bartels-Stewart solver
// for a quasi-triangular Lyapunov equation (Fortran 77: arguments by
// pointer, column-major, hidden CHARACTER lengths last).
extern "C" void dgees_(const char* jobvs, const char* sort, void* select, const int* n, double* a, const int* lda,
                       int* sdim, double* wr, double* wi, double* vs, const int* ldvs, double* work,
                       const int* lwork, int* bwork, int* info, std::size_t jobvs_len, std::size_t sort_len);
extern "C" void sb03my_(const char* trana, const int* n, const double* a, const int* lda, double* c, const int* ldc,
                        double* scale, int* info, std::size_t trana_len);

namespace antenna {
namespace {

// A = U T U^T with T in LAPACK's Schur canonical form (2 x 2 blocks with
// equal diagonal entries, which SB03MY needs), and the eigenvalues' real
// parts. false if DGEES fails.
struct Schur {
  Eigen::MatrixXd t, u;
  Eigen::VectorXd real_parts;
};
bool RealSchur(const Eigen::MatrixXd& a, Schur* schur) {
  const int n = static_cast<int>(a.rows());
  schur->t = a;
  schur->u.resize(n, n);
  Eigen::VectorXd wi(n);
  schur->real_parts.resize(n);
  int sdim = 0, info = 0, lwork = -1;
  double query = 0.0;
  dgees_("V", "N", nullptr, &n, schur->t.data(), &n, &sdim, schur->real_parts.data(), wi.data(), schur->u.data(), &n,
         &query, &lwork, nullptr, &info, 1, 1);
  if (info != 0) return false;
  lwork = std::max(3 * n, static_cast<int>(query));
  std::vector<double> work(static_cast<size_t>(lwork));
  dgees_("V", "N", nullptr, &n, schur->t.data(), &n, &sdim, schur->real_parts.data(), wi.data(), schur->u.data(), &n,
         work.data(), &lwork, nullptr, &info, 1, 1);
  return info == 0;
}

// X with op(M)^T X + X op(M) = -I for M = T - s I quasi-triangular
// ('N': M^T X + X M, 'T': M X + X M^T). false where SB03MY had to perturb
// (M and -M with close eigenvalues: s at alpha) or scaled the solution.
bool SolveLyapunov(const Eigen::MatrixXd& m, const char* trana, Eigen::MatrixXd* x) {
  const int n = static_cast<int>(m.rows());
  *x = -Eigen::MatrixXd::Identity(n, n);
  double scale = 1.0;
  int info = 0;
  sb03my_(trana, &n, m.data(), &n, x->data(), &n, &scale, &info, 1);
  return info == 0 && scale == 1.0;
}

}  // namespace

SmoothedAbscissa SmoothedSpectralAbscissa(const Eigen::MatrixXd& a, double epsilon, bool with_gradient) {
  if (a.rows() != a.cols() || a.rows() < 1) throw std::invalid_argument("smoothed abscissa: A must be square");
  if (!(epsilon > 0.0 && epsilon <= 1e6)) throw std::invalid_argument("smoothed abscissa: epsilon must be in (0, 1e6]");
  SmoothedAbscissa r;
  if (!a.allFinite()) return r;
  const Eigen::Index n = a.rows();
  // One Schur factorisation serves every s: A - s I = U (T - s I) U^T, and
  // the right-hand side -I is invariant under U, so P = U P~ U^T with
  // (T - s I)^T P~ + P~ (T - s I) = -I, trace P = trace P~, and likewise Q.
  Schur schur;
  if (!RealSchur(a, &schur)) return r;
  r.abscissa = schur.real_parts.maxCoeff();
  const double target = -std::log(epsilon);  // log trace P = log(1 / epsilon)
  // h(s) = log trace P(s) - log(1/epsilon): +infinity at alpha, decreasing.
  struct Eval {
    bool ok;
    double h, dh;
    Eigen::MatrixXd p, q;  // P~, Q~ in the Schur basis
  };
  const auto evaluate = [&](double s, bool dual) {
    Eval e{false, 0.0, 0.0, {}, {}};
    const Eigen::MatrixXd m = schur.t - s * Eigen::MatrixXd::Identity(n, n);
    if (!SolveLyapunov(m, "N", &e.p)) return e;
    const double trace = e.p.trace();
    if (!std::isfinite(trace) || !(trace > 0.0)) return e;
    e.h = std::log(trace) - target;
    if (dual) {
      if (!SolveLyapunov(m, "T", &e.q)) return e;  // M Q + Q M^T = -I
      e.dh = -2.0 * (e.p * e.q).trace() / trace;    // d trace P / ds = -2 trace(P Q)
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
    const Eigen::MatrixXd pq = schur.u * (e.p * e.q) * schur.u.transpose();
    r.gradient = pq / pq.trace();  // d s / dA = P Q / trace(P Q)
  }
  r.ok = true;
  return r;
}

}  // namespace antenna
