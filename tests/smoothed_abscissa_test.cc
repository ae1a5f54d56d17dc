// The smoothed spectral abscissa (design/smoothed_abscissa.h): its defining
// integral by quadrature of the matrix exponential (a second route to
// trace P), the closed form of a diagonal matrix, the gradient against
// central differences, its approach to the spectral abscissa, and the
// Schur-form Lyapunov solves against the Kronecker form on larger matrices.

#include "design/smoothed_abscissa.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

namespace antenna {
namespace {

// A stable, strongly non-normal matrix (an ill-conditioned eigenbasis, as
// the closed loops at the max_decay optima have).
Eigen::MatrixXd NonNormal() {
  Eigen::MatrixXd a(4, 4);
  a << -1.0, 30.0, 0.0, 2.0,  //
      0.0, -1.2, 25.0, 0.0,   //
      -0.5, 0.0, -1.5, 10.0,  //
      0.0, 0.3, 0.0, -2.0;
  return a;
}

// trace P(s) by the Kronecker form: vec(M^T P + P M) = (I (x) M^T + M^T (x)
// I) vec(P), one dense LU of n^2 x n^2 (the route SB03MY replaces).
double KroneckerTraceP(const Eigen::MatrixXd& a, double s) {
  const Eigen::Index n = a.rows();
  const Eigen::MatrixXd m = a - s * Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index l = 0; l < n; ++l) {
        k(j * n + i, j * n + l) += m(l, i);
        k(j * n + i, l * n + i) += m(l, j);
      }
  const Eigen::VectorXd minus_identity = -Eigen::VectorXd::Map(Eigen::MatrixXd::Identity(n, n).eval().data(), n * n);
  const Eigen::VectorXd p = k.partialPivLu().solve(minus_identity);
  return Eigen::Map<const Eigen::MatrixXd>(p.data(), n, n).trace();
}

TEST(SmoothedAbscissa, SchurSolvesAgreeWithTheKroneckerForm) {
  // Random matrices of 6 and 16 states with complex pairs (Schur blocks of
  // 2 x 2): at the returned s the Kronecker route's trace P must be
  // 1/epsilon. Its own rounding (cond(K) eps, K of 256 x 256) bounds the
  // agreement: 1e-9 relative.
  std::mt19937 rng(21);
  std::normal_distribution<double> normal;
  for (int n : {6, 16}) {
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) a(i, j) = normal(rng);
    const double epsilon = 1e-3;
    const SmoothedAbscissa r = SmoothedSpectralAbscissa(a, epsilon, false);
    ASSERT_TRUE(r.ok) << n;
    const double alpha = Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues().real().maxCoeff();
    EXPECT_NEAR(r.abscissa, alpha, 1e-12 * std::max(1.0, std::abs(alpha))) << n;
    EXPECT_NEAR(KroneckerTraceP(a, r.value) * epsilon, 1.0, 1e-9) << n;
  }
}

TEST(SmoothedAbscissa, DiagonalMatrixHasTheClosedForm) {
  // trace P = sum 1 / (2 (s - a_i)) = 1 / epsilon, solved by bisection.
  const Eigen::Vector3d d(-1.0, -2.0, -3.0);
  const double epsilon = 1e-3;
  double lo = -1.0 + 1e-15, hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double s = 0.5 * (lo + hi);
    const double trace = (0.5 / (s - d.array())).sum();
    (trace > 1.0 / epsilon ? lo : hi) = s;
  }
  const SmoothedAbscissa r = SmoothedSpectralAbscissa(Eigen::MatrixXd(d.asDiagonal()), epsilon, true);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.value, 0.5 * (lo + hi), 1e-13);
  EXPECT_EQ(r.abscissa, -1.0);
  // s - alpha ~ epsilon / 2 for the one dominant eigenvalue.
  EXPECT_NEAR(r.value - r.abscissa, epsilon / 2, 1e-6);
  // The gradient: diagonal, summing to 1 (s moves with a shift of A).
  EXPECT_NEAR(r.gradient.trace(), 1.0, 1e-12);
  EXPECT_NEAR((r.gradient - Eigen::MatrixXd(r.gradient.diagonal().asDiagonal())).cwiseAbs().maxCoeff(), 0.0, 1e-12);
}

TEST(SmoothedAbscissa, TraceOfPIsTheIntegralOfTheTransientEnergy) {
  const Eigen::MatrixXd a = NonNormal();
  const double epsilon = 1e-2;
  const SmoothedAbscissa r = SmoothedSpectralAbscissa(a, epsilon, false);
  ASSERT_TRUE(r.ok);
  // integral_0^T |exp(M t)|_F^2 dt by Simpson's rule on a fine grid; the
  // tail beyond T decays like exp(-2 (s - alpha) t), T chosen so that it is
  // below 1e-9 of the whole.
  const Eigen::MatrixXd m = a - r.value * Eigen::MatrixXd::Identity(4, 4);
  const double rate = r.value - r.abscissa;
  const double t_end = 12.0 / rate;
  const int n = 200000;
  const double h = t_end / n;
  const Eigen::MatrixXd step = (m * h).exp();
  Eigen::MatrixXd e = Eigen::MatrixXd::Identity(4, 4);
  double integral = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    integral += w * e.squaredNorm();
    e = e * step;
  }
  integral *= h / 3.0;
  // Simpson's error h^4 f'''' is far below; rounding of 2e5 products ~1e-11.
  EXPECT_NEAR(integral * epsilon, 1.0, 1e-7);
  EXPECT_GT(r.value, r.abscissa);
}

TEST(SmoothedAbscissa, GradientEqualsCentralDifferences) {
  const Eigen::MatrixXd a = NonNormal();
  for (double epsilon : {1e-1, 1e-3}) {
    const SmoothedAbscissa r = SmoothedSpectralAbscissa(a, epsilon, true);
    ASSERT_TRUE(r.ok);
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        const double h = 1e-6;
        Eigen::MatrixXd ap = a, am = a;
        ap(i, j) += h;
        am(i, j) -= h;
        const double fd = (SmoothedSpectralAbscissa(ap, epsilon, false).value -
                           SmoothedSpectralAbscissa(am, epsilon, false).value) / (2 * h);
        // O(1) entries: truncation h^2 plus the root's 1e-15 relative / h.
        EXPECT_NEAR(r.gradient(i, j), fd, 1e-6 * std::max(1.0, std::abs(fd))) << epsilon << " " << i << "," << j;
      }
    }
  }
}

TEST(SmoothedAbscissa, ApproachesTheSpectralAbscissaFromAbove) {
  const Eigen::MatrixXd a = NonNormal();
  double previous = std::numeric_limits<double>::infinity();
  for (double epsilon : {1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
    const SmoothedAbscissa r = SmoothedSpectralAbscissa(a, epsilon, false);
    ASSERT_TRUE(r.ok) << epsilon;
    EXPECT_GT(r.value, r.abscissa) << epsilon;
    EXPECT_LT(r.value, previous) << epsilon;  // monotone in epsilon
    previous = r.value;
  }
  const double alpha = Eigen::EigenSolver<Eigen::MatrixXd>(a).eigenvalues().real().maxCoeff();
  // At epsilon 1e-6 the gap is the dominant eigenvalue's condition number
  // squared times epsilon / 2: small against alpha.
  EXPECT_LT(previous - alpha, 0.05 * std::abs(alpha));
  EXPECT_THROW(SmoothedSpectralAbscissa(a, 0.0, false), std::invalid_argument);
  EXPECT_THROW(SmoothedSpectralAbscissa(Eigen::MatrixXd::Zero(2, 3), 1e-3, false), std::invalid_argument);
}

}  // namespace
}  // namespace antenna
