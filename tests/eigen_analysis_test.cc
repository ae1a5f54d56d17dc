// Sections 4.3-4.4 and 5.2: eigenvalues, left and right eigenvectors, modes.

#include "linear/eigen_analysis.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <random>

#include "jobs/modes_job.h"
#include "linear/linearization.h"

namespace antenna {
namespace {

// An 8x8 eigenproblem is solved to about 1e-12 relative to its norm.
constexpr double kEigenTolerance = 1e-9;

// M q'' + C q' + K q = 0 with M SPD random, K = M^(1/2) Q diag(w^2) Q^T M^(1/2)
// and Rayleigh damping C = a M + b K: the eigenvalues are the roots of
// s^2 + (a + b w^2) s + w^2 = 0 for each w, known before solving anything.
struct KnownSpectrum {
  Eigen::MatrixXd a, b;
  std::vector<std::complex<double>> eigenvalues;
};

KnownSpectrum BuildKnownSpectrum(const std::vector<double>& omegas, double alpha, double beta) {
  const int n = static_cast<int>(omegas.size());
  std::mt19937 rng(42);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd g(n, n), r(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      g(i, j) = normal(rng);
      r(i, j) = normal(rng);
    }
  const Eigen::MatrixXd m = g * g.transpose() + n * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd q = r.householderQr().householderQ();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(m);
  const Eigen::MatrixXd root = es.operatorSqrt();
  Eigen::VectorXd w2(n);
  for (int i = 0; i < n; ++i) w2(i) = omegas[i] * omegas[i];
  const Eigen::MatrixXd k = root * q * w2.asDiagonal() * q.transpose() * root;
  const Eigen::MatrixXd c = alpha * m + beta * k;
  KnownSpectrum out;
  out.a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  out.b = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  out.a.topLeftCorner(n, n) = m;
  out.a.bottomRightCorner(n, n) = m;
  out.b.topRightCorner(n, n) = m;
  out.b.bottomLeftCorner(n, n) = -k;
  out.b.bottomRightCorner(n, n) = -c;
  for (double w : omegas) {
    const double zeta2 = alpha + beta * w * w;  // s^2 + zeta2 s + w^2
    const std::complex<double> disc = std::sqrt(std::complex<double>(zeta2 * zeta2 - 4 * w * w));
    out.eigenvalues.push_back((-zeta2 + disc) / 2.0);
    out.eigenvalues.push_back((-zeta2 - disc) / 2.0);
  }
  return out;
}

TEST(EigenAnalysis, RecoversAKnownSpectrum) {
  const std::vector<double> omegas = {0.4, 0.8, 1.5, 12.0};
  const KnownSpectrum ks = BuildKnownSpectrum(omegas, 0.01, 0.002);
  const ModalAnalysis a = AnalyzeModes(ks.a, ks.b);
  ASSERT_EQ(a.modes.size(), 4u);
  for (size_t i = 0; i < omegas.size(); ++i) {
    const std::complex<double> expected = ks.eigenvalues[2 * i].imag() > 0
                                              ? ks.eigenvalues[2 * i]
                                              : ks.eigenvalues[2 * i + 1];
    EXPECT_NEAR(std::abs(a.modes[i].eigenvalue - expected), 0.0, kEigenTolerance * 12.0);
    EXPECT_NEAR(a.modes[i].natural_frequency_rad_s, omegas[i], kEigenTolerance * 12.0);
    // Rayleigh damping: beta_k = (alpha/w + beta w)/2.
    EXPECT_NEAR(a.modes[i].damping_ratio, 0.5 * (0.01 / omegas[i] + 0.002 * omegas[i]),
                kEigenTolerance);
  }
}

TEST(EigenAnalysis, LeftAndRightVectorsAreBiorthonormal) {
  const KnownSpectrum ks = BuildKnownSpectrum({0.3, 1.1, 2.5, 9.0}, 0.02, 0.001);
  const ModalAnalysis a = AnalyzeModes(ks.a, ks.b);
  const Eigen::MatrixXcd ac = ks.a.cast<std::complex<double>>();
  const Eigen::MatrixXcd bc = ks.b.cast<std::complex<double>>();
  const Eigen::MatrixXcd psi_a_phi = a.left.transpose() * ac * a.right;
  const Eigen::MatrixXcd psi_b_phi = a.left.transpose() * bc * a.right;
  for (int i = 0; i < 8; ++i) {
    ASSERT_TRUE(a.normalized[i]);
    for (int j = 0; j < 8; ++j) {
      // (5.13.1), (5.13.2)
      EXPECT_NEAR(std::abs(psi_a_phi(j, i) - (i == j ? 1.0 : 0.0)), 0.0, kEigenTolerance);
      EXPECT_NEAR(std::abs(psi_b_phi(j, i) - (i == j ? a.eigenvalues(i) : 0.0)), 0.0,
                  kEigenTolerance * 10);
    }
    // (5.12.L): lambda A^T psi = B^T psi
    const Eigen::VectorXcd residual =
        a.eigenvalues(i) * ac.transpose() * a.left.col(i) - bc.transpose() * a.left.col(i);
    EXPECT_LT(residual.norm(), kEigenTolerance * 10 * a.left.col(i).norm() * ks.b.norm());
  }
}

TEST(EigenAnalysis, AgreesWithTheGeneralizedSolverOnAllThreeCases) {
  for (int c = 0; c < 3; ++c) {
    SystemParameters p;
    if (c == 1) p.gimbal.stiffness_Nm_per_rad = 7.1442e4;
    if (c == 2) p.gimbal.damping_Nms_per_rad = 2.0e3;
    for (ModelVariant v : {ModelVariant::kReport1992, ModelVariant::kConsistent}) {
      const LinearizedSystem lin = Linearize(AntennaModel(p, v), M_PI / 2);
      const ModalAnalysis ours = AnalyzeModes(lin.FirstOrderA(), lin.FirstOrderB());
      // Eigen's QZ-based solver of B v = lambda A v, a different algorithm.
      Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> ges(Eigen::MatrixXd(lin.FirstOrderB()),
                                                         Eigen::MatrixXd(lin.FirstOrderA()));
      const Eigen::VectorXcd theirs_vector = ges.eigenvalues();
      std::vector<std::complex<double>> theirs(theirs_vector.data(), theirs_vector.data() + 8);
      for (int k = 0; k < 8; ++k) {
        const std::complex<double> l = ours.eigenvalues(k);
        double nearest = 1e300;
        for (const auto& t : theirs) nearest = std::min(nearest, std::abs(t - l));
        // A defective double zero (free hinge) is found to about sqrt(eps).
        EXPECT_LT(nearest, 1e-6) << "case " << c + 1 << " " << ToString(v) << " eigenvalue " << l;
      }
    }
  }
}

TEST(EigenAnalysis, EigenvaluesAreSortedByImaginaryThenRealPart) {
  SystemParameters p;
  p.gimbal.damping_Nms_per_rad = 2.0e3;
  const ModesJobResult r = RunModesJob(AntennaModel(p, ModelVariant::kReport1992), M_PI / 2);
  const Eigen::VectorXcd& e = r.analysis.eigenvalues;
  for (int k = 1; k < 8; ++k) {
    EXPECT_TRUE(e(k - 1).imag() < e(k).imag() ||
                (e(k - 1).imag() == e(k).imag() && e(k - 1).real() <= e(k).real()));
  }
}

TEST(EigenAnalysis, FreeHingeHasARigidBodyModeWithFiniteNumbers) {
  const ModesJobResult r =
      RunModesJob(AntennaModel(SystemParameters{}, ModelVariant::kReport1992), M_PI / 2);
  const ModalAnalysis& a = r.analysis;
  ASSERT_EQ(a.modes.size(), 4u);
  EXPECT_EQ(a.modes[0].kind, ModeKind::kRigidBody);
  EXPECT_EQ(a.modes[0].damping_ratio, 0.0);
  EXPECT_EQ(a.modes[0].omega_rad_s, 0.0);
  // Its shape is the gimbal turning alone (report, 4.4.2: (0, 0, 1, 0)).
  EXPECT_NEAR(std::abs(a.modes[0].shape(2)), 1.0, 1e-12);
  EXPECT_LT(std::abs(a.modes[0].shape(0)) + std::abs(a.modes[0].shape(1)) +
                std::abs(a.modes[0].shape(3)),
            1e-6);
  for (const Mode& m : a.modes) {
    EXPECT_TRUE(std::isfinite(m.damping_ratio));
    EXPECT_TRUE(std::isfinite(m.omega_rad_s));
  }
  for (int k = 0; k < 8; ++k) EXPECT_TRUE(a.left.col(k).allFinite());
  for (int k = 1; k < 4; ++k) EXPECT_EQ(a.modes[k].kind, ModeKind::kOscillatory);
}

TEST(EigenAnalysis, DampedCaseRealPartsSumToTheTrace) {
  SystemParameters p;
  p.gimbal.damping_Nms_per_rad = 2.0e3;
  const AntennaModel model(p, ModelVariant::kReport1992);
  const ModesJobResult r = RunModesJob(model, M_PI / 2);
  // trace(A^-1 B) = -trace(M^-1 C) = -D (M^-1)_33.
  const double trace = -2.0e3 * r.system.mass.inverse()(2, 2);
  EXPECT_NEAR(r.analysis.real_part_sum, trace, 1e-12 * std::abs(trace));
  EXPECT_EQ(r.analysis.modes[0].kind, ModeKind::kRigidBody);
  // With damping every non-rigid mode decays.
  for (int k = 1; k < 4; ++k) EXPECT_GT(r.analysis.modes[k].damping_ratio, 0.0);
}

// An odd size (a plant with one controller state) is solved: the real
// eigenvalue left over is in no mode.
TEST(EigenAnalysis, AnOddSizeLeavesOneRealEigenvalueOutOfTheModes) {
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(3, 3);
  b(0, 1) = 1.0;   // x1' = x2
  b(1, 0) = -4.0;  // x2' = -4 x1: +-2i
  b(2, 2) = -5.0;  // x3' = -5 x3
  const ModalAnalysis a = AnalyzeModes(Eigen::MatrixXd::Identity(3, 3), b);
  ASSERT_EQ(a.eigenvalues.size(), 3);
  ASSERT_EQ(a.modes.size(), 1u);
  EXPECT_NEAR(a.modes[0].omega_rad_s, 2.0, 1e-14);
  EXPECT_NEAR(a.eigenvalues.real().minCoeff(), -5.0, 1e-14);
}

TEST(EigenAnalysis, RejectsBadInput) {
  EXPECT_THROW(AnalyzeModes(Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Identity(4, 4)),
               std::invalid_argument);
  EXPECT_THROW(AnalyzeModes(Eigen::MatrixXd::Identity(3, 4), Eigen::MatrixXd::Identity(3, 4)),
               std::invalid_argument);
  EXPECT_THROW(AnalyzeModes(Eigen::MatrixXd::Zero(4, 4), Eigen::MatrixXd::Identity(4, 4)),
               std::invalid_argument);
  EigenAnalysisOptions bad;
  bad.zero_tolerance_relative = 0.0;
  EXPECT_THROW(AnalyzeModes(Eigen::MatrixXd::Identity(4, 4), Eigen::MatrixXd::Identity(4, 4), bad),
               std::invalid_argument);
}

}  // namespace
}  // namespace antenna
