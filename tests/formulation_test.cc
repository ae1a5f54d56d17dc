// Section 2 of the gain-design issue: the closed-loop torque samples, their
// exact gradient, and the optimization formulations' Jacobians.

#include "design/formulation.h"

#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include "design/closed_loop_response.h"
#include "jobs/design_job.h"
#include "report_values.h"

namespace antenna {
namespace {

DesignPlant Plant() {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  return {Linearize(model, M_PI / 2), model.normalization_kgm2()};
}
Vector8d ReportGains() { return testing_values::ReportGainVector(); }
Vector8d Tau2() { return Vector8d(testing_values::ReportTau2Deviation().data()); }

TEST(ClosedLoopTorque, EqualsTheDirectMatrixExponential) {
  const DesignPlant plant = Plant();
  const TorqueSamples u = ClosedLoopTorque(plant, ReportGains(), Tau2(), 60.0, 13, false);
  const Matrix8d a_cl = plant.ClosedLoopMatrix(ReportGains());
  for (size_t i = 0; i < u.t.size(); ++i) {
    const Vector8d z = (a_cl * u.t[i]).exp() * Tau2();
    const double direct = -plant.normalization_kgm2 * ReportGains().dot(z);
    // Stepping by Phi accumulates rounding over 12 steps only.
    EXPECT_NEAR(u.torque_Nm[i], direct, 1e-9 * 30.0) << "t " << u.t[i];
  }
}

TEST(ClosedLoopTorque, GradientEqualsCentralDifferences) {
  const DesignPlant plant = Plant();
  const Vector8d g = ReportGains();
  const TorqueSamples u = ClosedLoopTorque(plant, g, Tau2(), 30.0, 61, true);
  for (int l = 0; l < 8; ++l) {
    const double h = 1e-7;  // gains ~1e-4..1e-1; u ~30 Nm: rounding ~1e-7 Nm
    Vector8d gp = g, gm = g;
    gp(l) += h;
    gm(l) -= h;
    const TorqueSamples up = ClosedLoopTorque(plant, gp, Tau2(), 30.0, 61, false);
    const TorqueSamples um = ClosedLoopTorque(plant, gm, Tau2(), 30.0, 61, false);
    double scale = 0.0;
    for (const auto& row : u.gradient) scale = std::max(scale, std::abs(row(l)));
    for (size_t i = 0; i < u.t.size(); ++i) {
      const double fd = (up.torque_Nm[i] - um.torque_Nm[i]) / (2 * h);
      EXPECT_NEAR(u.gradient[i](l), fd, 1e-5 * scale) << "gain " << l << " t " << u.t[i];
    }
  }
}

TEST(GainFormulation, ConstraintJacobiansEqualCentralDifferences) {
  for (FormulationKind kind :
       {FormulationKind::kMinNorm, FormulationKind::kMaxDecay, FormulationKind::kMinPeakTorque}) {
    FormulationOptions o;
    o.kind = kind;
    o.omega_min_rad_s = {0.1, 0.3, 1.0, 9.0};  // windows active, so their rows are checked
    o.omega_max_rad_s = {1.0, 1.0, 2.0, 11.0};
    o.samples = 41;
    o.horizon_s = 20.0;
    o.initial_deviation = Tau2();
    const GainFormulation f(Plant(), o);
    std::vector<double> x = f.StartingPoint(ReportGains());
    for (double& v : x) v *= 1.01;  // off the start, where rows are not degenerate
    const int n = f.num_variables(), m = f.num_constraints();
    std::vector<double> c(m), jac(static_cast<size_t>(m) * n), cp(m), cm(m);
    f.Constraints(x.data(), c.data(), jac.data());
    std::vector<double> grad(n);
    f.Objective(x.data(), grad.data());
    for (int j = 0; j < n; ++j) {
      const double h = 1e-6;
      std::vector<double> xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      f.Constraints(xp.data(), cp.data(), nullptr);
      f.Constraints(xm.data(), cm.data(), nullptr);
      for (int i = 0; i < m; ++i) {
        EXPECT_NEAR(jac[static_cast<size_t>(i) * n + j], (cp[i] - cm[i]) / (2 * h), 1e-5)
            << ToString(kind) << " row " << i << " variable " << j;
      }
      const double fd = (f.Objective(xp.data(), nullptr) - f.Objective(xm.data(), nullptr)) / (2 * h);
      EXPECT_NEAR(grad[j], fd, 1e-6 * std::max(1.0, std::abs(fd))) << ToString(kind);
    }
  }
}

DesignJobInput ReportDesign(const std::string& method, const std::string& solver) {
  DesignJobInput in;
  in.method = method;
  in.solver.algorithm = solver;
  for (int i = 0; i < 8; ++i) in.verification.initial_deviation[i] = Tau2()(i);
  return in;
}

TEST(DesignJob, MinPeakTorqueBeatsTheReportDesignAndMeetsItsConstraints) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  const DesignJobResult r = RunDesignJob(model, ReportDesign("min_peak_torque", "LN_COBYLA"));
  // COBYLA ends at its evaluation cap (3000; still so at 30000): an honest
  // budget_exhausted, not a success, though the iterate is feasible.
  EXPECT_EQ(r.termination, DesignTermination::kBudgetExhausted) << r.message;
  EXPECT_FALSE(r.success);
  ASSERT_TRUE(r.has_gains && r.verified);
  EXPECT_LT(r.constraint_violation, 1e-6);
  for (double beta : r.closed_loop.damping_ratios) EXPECT_GE(beta, 0.1 - 1e-6);
  // The report's design needs 29.3 Nm from this state.
  EXPECT_LT(r.linear.peak_torque_Nm, 25.0);
}

TEST(DesignJob, MaxDecayStaysInsideThirtyNewtonMetres) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  const DesignJobResult r = RunDesignJob(model, ReportDesign("max_decay", "LN_COBYLA"));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_LE(r.linear.peak_torque_Nm, 30.0);
  EXPECT_FALSE(r.nonlinear.saturated);
  // The report's design decays at 0.0239 1/s.
  EXPECT_GT(r.closed_loop.slowest_decay_rate_per_s, 0.05);
}

TEST(DesignJob, MinNormRespectsAFrequencyWindow) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  DesignJobInput in = ReportDesign("min_norm", "LN_COBYLA");  // SLSQP stalls: the start misses the window
  in.formulation.reference_gains = ReportGains();  // stay near the report's design
  in.formulation.omega_min_rad_s = {0.0, 0.0, 0.0, 10.4};  // EIGOP puts mode 4 at 10.12
  const DesignJobResult r = RunDesignJob(model, in);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_GE(r.closed_loop.omega_rad_s[3], 10.4 - 1e-6);
  EXPECT_LE(r.linear.peak_torque_Nm, 30.0);
  for (double beta : r.closed_loop.damping_ratios) EXPECT_GE(beta, 0.1 - 1e-6);
}

TEST(DesignJob, AnUnknownSolverIsRejected) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  EXPECT_THROW(RunDesignJob(model, ReportDesign("max_decay", "LD_NEWTON_MAGIC")), std::invalid_argument);
}

}  // namespace
}  // namespace antenna

namespace antenna {
namespace {

TEST(DesignJob, MultiStartIsTheSameWithOneAndTwoThreads) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  DesignJobInput in = ReportDesign("max_decay", "LN_COBYLA");
  in.starts = 4;
  in.seed = 7;
  in.threads = 1;
  const DesignJobResult one = RunDesignJob(model, in);
  in.threads = 2;
  const DesignJobResult two = RunDesignJob(model, in);
  ASSERT_EQ(one.starts.size(), 4u);
  ASSERT_EQ(two.starts.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(one.starts[k].gains, two.starts[k].gains) << "start " << k;
    EXPECT_EQ(one.starts[k].termination, two.starts[k].termination) << "start " << k;
  }
  EXPECT_EQ(one.best_start, two.best_start);
  EXPECT_EQ(one.gains_report, two.gains_report);
  // Start 0 is the single-start design; the best is at least as good.
  in.starts = 1;
  const DesignJobResult single = RunDesignJob(model, in);
  EXPECT_EQ(single.gains_report, one.starts[0].gains);
  if (one.success && single.success) {
    EXPECT_GE(one.closed_loop.slowest_decay_rate_per_s, single.closed_loop.slowest_decay_rate_per_s - 1e-12);
  }
}

}  // namespace
}  // namespace antenna
