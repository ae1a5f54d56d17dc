// Section 5: closed-loop sensitivities and the EIGOP design.

#include "design/eigop.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "jobs/design_job.h"
#include "report_values.h"

namespace antenna {
namespace {

DesignPlant Plant(ModelVariant v) {
  const AntennaModel model(SystemParameters{}, v);
  return {Linearize(model, M_PI / 2), model.normalization_kgm2()};
}

Vector8d ReportGains() { return testing_values::ReportGainVector(); }

// Eigenvalue of `a` nearest `l`.
std::complex<double> Nearest(const ModalAnalysis& a, std::complex<double> l) {
  Eigen::Index k = 0;
  (a.eigenvalues.array() - l).abs().minCoeff(&k);
  return a.eigenvalues(k);
}

TEST(ClosedLoop, SensitivitiesEqualCentralDifferences) {
  for (ModelVariant v : {ModelVariant::kReport1992, ModelVariant::kConsistent}) {
    const DesignPlant plant = Plant(v);
    const Vector8d g = ReportGains();
    const ClosedLoopEigen ce = ClosedLoopEigenSensitivities(plant, g);
    for (Eigen::Index k = 0; k < ce.analysis.eigenvalues.size(); ++k) {
      const std::complex<double> l = ce.analysis.eigenvalues(k);
      for (int j = 0; j < 8; ++j) {
        const double h = 1e-6;  // gains are 1e-4..1e-1: truncation 1e-12, rounding 1e-9
        Vector8d gp = g, gm = g;
        gp(j) += h;
        gm(j) -= h;
        const std::complex<double> fd =
            (Nearest(AnalyzeModes(plant.A(), plant.ClosedLoopB(gp)), l) -
             Nearest(AnalyzeModes(plant.A(), plant.ClosedLoopB(gm)), l)) / (2 * h);
        const double scale = std::max(1.0, ce.gradients.row(k).cwiseAbs().maxCoeff());
        // Central differences: O(h^2) truncation, ~1e-16/h rounding.
        EXPECT_NEAR(std::abs(ce.gradients(k, j) - fd), 0.0, 1e-5 * scale)
            << ToString(v) << " eigenvalue " << l << " gain " << j;
      }
      // (5.57), (5.58) from the same finite differences.
      if (l.imag() > 0.0) {
        const Eigen::Matrix<double, 1, 8> db = DampingRatioGradient(l, ce.gradients.row(k));
        for (int j = 0; j < 8; ++j) {
          const double h = 1e-6;
          Vector8d gp = g, gm = g;
          gp(j) += h;
          gm(j) -= h;
          auto beta = [&](const Vector8d& gg) {
            const std::complex<double> x = Nearest(AnalyzeModes(plant.A(), plant.ClosedLoopB(gg)), l);
            return -x.real() / std::abs(x);
          };
          EXPECT_NEAR(db(j), (beta(gp) - beta(gm)) / (2 * h), 1e-5 * std::max(1.0, db.cwiseAbs().maxCoeff()));
        }
      }
    }
  }
}

TEST(Eigop, ReproducesTheReportsGainVector) {
  const EigopSummary s = DesignEigop(Plant(ModelVariant::kReport1992));
  ASSERT_EQ(s.termination, EigopTermination::kConverged) << s.BriefReport();
  const Vector8d report = ReportGains();
  for (int i = 0; i < 8; ++i) {
    // The 0.1 % per component (the report prints 5 digits).
    EXPECT_NEAR(s.gains(i), report(i), 1e-3 * std::abs(report(i))) << "g" << i + 1;
  }
  ASSERT_EQ(s.history.size(), 10u);
  for (const EigopStep& step : s.history) EXPECT_LE(step.iterations, 3);
  for (size_t k = 0; k < 4; ++k) EXPECT_NEAR(s.achieved[4 + k], 0.1, 1e-5);
}

// The gain that puts the closed-loop eigenvalues at `poles` (Im > 0; their
// conjugates follow), from det(lambda A - B(g)) = 0: with B(g) = B0 - N c g^T,
// det(lambda A - B0) (1 + N g^T (lambda A - B0)^-1 c) = 0, so each pole gives
// the complex linear equation N g^T (lambda A - B0)^-1 c = -1.
Vector8d PolePlacement(const DesignPlant& plant, const std::vector<std::complex<double>>& poles) {
  Eigen::Matrix<double, 8, 8> m;
  Eigen::Matrix<double, 8, 1> rhs;
  const Eigen::MatrixXcd a = plant.A().cast<std::complex<double>>();
  const Eigen::MatrixXcd b0 = plant.system.FirstOrderB().cast<std::complex<double>>();
  const Eigen::VectorXcd c = plant.InputColumn().cast<std::complex<double>>();
  for (int j = 0; j < 4; ++j) {
    const Eigen::VectorXcd x = (poles[j] * a - b0).partialPivLu().solve(c) * plant.normalization_kgm2;
    m.row(2 * j) = x.real().transpose();
    m.row(2 * j + 1) = x.imag().transpose();
    rhs(2 * j) = -1.0;
    rhs(2 * j + 1) = 0.0;
  }
  return m.fullPivLu().solve(rhs);
}

TEST(Eigop, AllEightTargetsFixTheGainAsPolePlacementDoes) {
  for (ModelVariant v : {ModelVariant::kReport1992, ModelVariant::kConsistent}) {
    const DesignPlant plant = Plant(v);
    const EigopSummary s = DesignEigop(plant);
    ASSERT_EQ(s.termination, EigopTermination::kConverged) << s.BriefReport();
    const Vector8d placed = PolePlacement(plant, s.eigenvalues);
    // The iteration stops at a relative object error of 1e-5: the gains
    // agree to that order.
    EXPECT_LT((placed - s.gains).norm(), 1e-4 * s.gains.norm())
        << ToString(v) << "\n" << placed.transpose() << "\n" << s.gains.transpose();
  }
}

TEST(Eigop, FewerTargetsThanGainsGiveTheMinimumNormChange) {
  const DesignPlant plant = Plant(ModelVariant::kConsistent);
  EigopOptions o;
  o.target_frequencies = false;  // 4 targets, 8 gains: a family of solutions
  const EigopSummary s = DesignEigop(plant, o);
  ASSERT_EQ(s.termination, EigopTermination::kConverged) << s.BriefReport();
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(s.achieved[k], 0.1, 1e-5);
  // Compared with the fully fixed design, the free frequencies let the
  // minimum-norm iteration stay closer to the initial gains.
  const EigopSummary fixed = DesignEigop(plant);
  EXPECT_LT((s.gains - o.initial_gains).norm(), (fixed.gains - o.initial_gains).norm());
}

TEST(Eigop, ZeroInitialGainIsReportedAsALostMode) {
  // (5.67): g = 0 leaves the free gimbal's rigid-body mode.
  EigopOptions o;
  o.initial_gains.setZero();
  const EigopSummary s = DesignEigop(Plant(ModelVariant::kReport1992), o);
  EXPECT_EQ(s.termination, EigopTermination::kLostMode);
  EXPECT_FALSE(s.message.empty());
}

TEST(Eigop, TooFewHomotopyStepsDoNotConvergeSilently) {
  EigopOptions o;
  o.homotopy_steps = 1;
  o.max_inner_iterations = 1;
  o.damping_ratios.assign(4, 0.5);
  const EigopSummary s = DesignEigop(Plant(ModelVariant::kReport1992), o);
  EXPECT_NE(s.termination, EigopTermination::kConverged);
  EXPECT_FALSE(s.history.empty());
}

TEST(Eigop, OptionsAreValidated) {
  EigopOptions o;
  o.damping_ratios = {0.1, 1.2, 0.1, 0.1};
  std::string error;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THROW(DesignEigop(Plant(ModelVariant::kReport1992), o), std::invalid_argument);
}

TEST(DesignJob, VerifiesTheReportDesignBySimulation) {
  DesignJobInput in;
  in.verification.initial_deviation = testing_values::ReportTau2Deviation();
  const DesignJobResult r = RunDesignJob(AntennaModel(SystemParameters{}, ModelVariant::kReport1992), in);
  ASSERT_TRUE(r.success);
  EXPECT_TRUE(r.closed_loop.stable);
  EXPECT_LE(r.linear.peak_torque_Nm, 30.0);
  EXPECT_FALSE(r.nonlinear.saturated);
  EXPECT_EQ(r.constraint_violation, 0.0);
  // Slowest decay: beta omega_0 of mode 1 = 0.1 * 0.2388 rad/s.
  EXPECT_NEAR(r.closed_loop.slowest_decay_rate_per_s, 0.1 * std::abs(r.eigop.eigenvalues[0]), 1e-6);
}

}  // namespace
}  // namespace antenna
