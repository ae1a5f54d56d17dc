// Section 2 of the gain-design issue: the closed-loop torque samples, their
// exact gradient, and the optimization formulations' Jacobians.

#include "design/formulation.h"
#include "design/formulation_registry.h"

#include <gtest/gtest.h>

#include <array>
#include <complex>

#include <Eigen/Eigenvalues>

#include <unsupported/Eigen/MatrixFunctions>

#include "design/closed_loop_response.h"
#include "jobs/design_job.h"
#include "formulation_check.h"
#include "report_values.h"

namespace antenna {
namespace {

DesignPlant Plant() {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  return {Linearize(model, M_PI / 2), model.normalization_kgm2()};
}
Vector8d ReportGains() { return testing_values::ReportGainVector(); }
Vector8d Tau2() { return Vector8d(testing_values::ReportTau2Deviation().data()); }

// The closed loop's eigenvalues by a route of their own: M q'' + C q' + K q
// = b u with u = -k_q.q - k_v.q' (k the SI gains) assembled here from the
// second-order matrices as [[0, I], [-M^-1 (K + b k_q), -M^-1 (C + b k_v)]]
// and given to Eigen's general eigensolver, instead of AnalyzeClosedLoop's
// first-order pencil (A, B - b k) and AnalyzeModes.
Eigen::VectorXcd HandAssembledClosedLoopEigenvalues(const LinearizedSystem& lin, const Vector8d& gains_si) {
  const Eigen::Matrix4d m_inv = lin.mass.inverse();
  Matrix8d a = Matrix8d::Zero();
  a.topRightCorner<4, 4>() = Eigen::Matrix4d::Identity();
  a.bottomLeftCorner<4, 4>() = -m_inv * (lin.stiffness + lin.input * gains_si.head<4>().transpose());
  a.bottomRightCorner<4, 4>() = -m_inv * (lin.damping + lin.input * gains_si.tail<4>().transpose());
  return Eigen::EigenSolver<Matrix8d>(a).eigenvalues();
}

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

// Gains whose closed loop has a conjugate pair turning into two real
// eigenvalues: the report's gains with g7 raised by t (the report-1992
// model turns its fastest mode real at t* = 0.00715).
struct Coalescence {
  DesignPlant plant = Plant();
  Vector8d At(double t) const {
    Vector8d g = ReportGains();
    g(6) += t;
    return g;
  }
  int RealEigenvalues(double t) const {
    const ModalAnalysis a = AnalyzeModes(plant.A(), plant.ClosedLoopB(At(t)));
    return static_cast<int>((a.eigenvalues.imag().array() == 0.0).count());
  }
  double Split() const {  // bisection to the last t with every mode oscillating
    double lo = 0.0, hi = 0.01;
    EXPECT_EQ(RealEigenvalues(lo), 0);
    EXPECT_EQ(RealEigenvalues(hi), 2);
    for (int i = 0; i < 60; ++i) (RealEigenvalues(0.5 * (lo + hi)) == 0 ? lo : hi) = 0.5 * (lo + hi);
    return lo;
  }
};

// At the report's gains (four oscillating modes) and past a coalescence
// (a pair turned real: the decay rows' real-pair form).
TEST(GainFormulation, ConstraintJacobiansEqualCentralDifferences) {
  for (const Vector8d& start : {ReportGains(), Coalescence().At(0.05)})
  for (TorqueConstraint torque :
       {TorqueConstraint::kLocalReduction, TorqueConstraint::kSampled, TorqueConstraint::kAggregated}) {
    for (const std::string& kind : ObjectiveNames()) {
      FormulationOptions o;
      o.objective = kind;
      o.torque_constraint = torque;
      o.omega_min_rad_s = {0.1, 0.3, 1.0, 9.0};  // windows active, so their rows are checked
      // The bandwidth block added, active at the fastest mode (|lambda| 9.9).
      o.constraints = {"bandwidth"};
      o.max_natural_frequency_rad_s = 9.5;
      o.omega_max_rad_s = {1.0, 1.0, 2.0, 11.0};
      o.samples = 41;
      o.horizon_s = 20.0;
      o.initial_deviation = Tau2();
      const GainFormulation f(Plant(), o, start);
      std::vector<double> x = f.StartingPoint();
      for (double& v : x) v *= 1.01;  // off the start, where rows are not degenerate
      ExpectDerivativesMatchCentralDifferences(f, x, kind + " " + kTorqueConstraintNames.Name(torque));
    }
  }
}

// The decay rows keep a mode that turned real from going unstable: the
// damping rows alone count it as beta = 1 (the hole that let min_norm end
// at an unstable closed loop on the consistent model).
TEST(GainFormulation, DecayRowsHoldEveryEigenvalueBelowMinusSigmaMin) {
  FormulationOptions o;
  o.objective = "min_norm";
  o.samples = 41;
  o.horizon_s = 20.0;
  o.initial_deviation = Tau2();
  o.min_decay_rate_per_s = 0.01;
  const DesignPlant plant = Plant();
  const GainFormulation f(plant, o, ReportGains());
  const std::vector<double>& x = f.StartingPoint();
  std::vector<double> c(f.num_constraints());
  FormulationWorkspace w;
  f.Constraints(x.data(), c.data(), nullptr, &w);
  const ModalAnalysis a = AnalyzeModes(plant.A(), plant.ClosedLoopB(ReportGains()));
  const double abscissa = a.eigenvalues.real().maxCoeff();
  // Row 0 is the largest mean row: the spectral abscissa plus sigma_min
  // (all four modes oscillate at the report's gains); the mean rows 0-3 and
  // the product rows 4-7 are each sorted.
  EXPECT_NEAR(c[0], abscissa + 0.01, 1e-12);
  for (int k = 1; k < 4; ++k) EXPECT_LE(c[k], c[k - 1]) << "mean rows are sorted";
  for (int k = 5; k < 8; ++k) EXPECT_LE(c[k], c[k - 1]) << "product rows are sorted";
}


// The decay rows are the same constraint as Re lambda_k + sigma <= 0 on
// all eight eigenvalues: on gains with oscillating and with real modes, the
// largest row is positive exactly when the spectral abscissa exceeds -sigma.
TEST(GainFormulation, DecayRowsAreFeasibleExactlyWhenEveryEigenvalueIs) {
  FormulationOptions o;
  o.objective = "min_norm";
  o.samples = 41;
  o.horizon_s = 20.0;
  o.min_decay_rate_per_s = 0.01;
  const Coalescence path;
  const GainFormulation f(path.plant, o, ReportGains());
  const std::vector<double> x0 = f.StartingPoint();
  int with_real = 0, feasible = 0, cases = 0;
  for (double t = -0.02; t <= 0.5; t += 0.0025, ++cases) {
    const Vector8d g = path.At(t);
    std::vector<double> x(f.num_variables());
    for (int i = 0; i < 8; ++i) x[i] = x0[i] * g(i) / ReportGains()(i);
    std::vector<double> c(f.num_constraints());
    FormulationWorkspace w;
    f.Constraints(x.data(), c.data(), nullptr, &w);
    const double largest = *std::max_element(c.begin(), c.begin() + 8);
    const ModalAnalysis a = AnalyzeModes(path.plant.A(), path.plant.ClosedLoopB(g));
    const double abscissa = a.eigenvalues.real().maxCoeff();
    with_real += path.RealEigenvalues(t) > 0;
    feasible += abscissa <= -0.01;
    EXPECT_EQ(largest <= 0.0, abscissa <= -0.01) << "t " << t << ": rows " << largest << ", abscissa " << abscissa;
  }
  // The path covers both kinds of spectrum and both sides of the constraint.
  EXPECT_GT(with_real, 10);
  EXPECT_GT(feasible, 10);
  EXPECT_LT(feasible, cases - 10);
}

// Where a conjugate pair coalesces and turns real, Re lambda has a
// square-root branch (its derivative grows like 1/sqrt(t - t*)), but the
// decay rows are the pair's factor coefficients: their derivative is the
// same on both sides of t*.
TEST(GainFormulation, DecayRowsAreSmoothWhereAPairTurnsReal) {
  FormulationOptions o;
  o.objective = "min_norm";
  o.samples = 41;
  o.horizon_s = 20.0;
  const Coalescence path;
  const double split = path.Split();
  const GainFormulation f(path.plant, o, ReportGains());
  const std::vector<double> x0 = f.StartingPoint();
  const auto rows = [&](double t) {
    std::vector<double> x(f.num_variables());
    for (int i = 0; i < 8; ++i) x[i] = x0[i] * path.At(t)(i) / ReportGains()(i);
    std::vector<double> c(f.num_constraints());
    FormulationWorkspace w;
    f.Constraints(x.data(), c.data(), nullptr, &w);
    const ModalAnalysis a = AnalyzeModes(path.plant.A(), path.plant.ClosedLoopB(path.At(t)));
    const Eigen::VectorXd real_parts = a.eigenvalues.real();
    std::vector<double> re(real_parts.data(), real_parts.data() + 8);
    std::sort(re.begin(), re.end());
    c.resize(8);
    c.insert(c.end(), re.begin(), re.end());  // 8 rows, then the sorted Re lambda
    return c;
  };
  const double h = 1e-9;  // central differences of step 1e-9
  const auto derivative = [&](double t) {
    const std::vector<double> p = rows(t + h), m = rows(t - h);
    std::vector<double> out(p.size());
    for (size_t i = 0; i < p.size(); ++i) out[i] = (p[i] - m[i]) / (2 * h);
    return out;
  };
  // The jump of each derivative between t* - d and t* + d.
  const auto jumps = [&](double d) {
    const std::vector<double> before = derivative(split - d), after = derivative(split + d);
    std::array<double, 2> jump{0.0, 0.0};  // rows, Re lambda
    for (int i = 0; i < 8; ++i) {
      jump[0] = std::max(jump[0], std::abs(after[i] - before[i]));
      jump[1] = std::max(jump[1], std::abs(after[8 + i] - before[8 + i]));
    }
    return jump;
  };
  const std::array<double, 2> far = jumps(1e-6), near = jumps(1e-7);
  // Measured: the rows' derivatives (up to 3.9e3) jump by 1.2 at d = 1e-6
  // and by 0.13 at d = 1e-7, in proportion to d (a bounded second
  // derivative, no kink); Re lambda's jumps by 8e4 and 2.5e5, growing like
  // 1/sqrt(d).
  EXPECT_LT(near[0], 0.2 * far[0]) << "rows: " << far[0] << " then " << near[0];
  EXPECT_LT(near[0], 1.0);
  EXPECT_GT(near[1], 2.0 * far[1]) << "Re lambda: " << far[1] << " then " << near[1];
}

// A start whose closed loop cannot be evaluated is refused when the
// formulation is built (the design job reports it as start_failed).
TEST(GainFormulation, NonFiniteStartIsRefused) {
  FormulationOptions o;
  Vector8d g = ReportGains();
  g(2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(GainFormulation(Plant(), o, g), std::invalid_argument);
}

// The registry: every objective's blocks are registered, an epigraph block
// is one of them and can be one, and the keys each method reads follow from
// its units (the table design/inputs.md documents per method).
TEST(FormulationRegistry, EveryObjectiveComposesRegisteredBlocksAndDeclaresItsKeys) {
  for (const std::string& name : ObjectiveNames()) {
    const DesignObjective& o = ObjectiveNamed(name);
    EXPECT_EQ(name, o.name());
    const std::vector<std::string> blocks = o.blocks();
    ASSERT_FALSE(blocks.empty()) << name;
    for (const std::string& b : blocks) EXPECT_NO_THROW(ConstraintBlockNamed(b)) << name << ": " << b;
    if (o.epigraph_block()) {
      EXPECT_NE(std::find(blocks.begin(), blocks.end(), o.epigraph_block()), blocks.end()) << name;
      EXPECT_TRUE(ConstraintBlockNamed(o.epigraph_block()).can_be_epigraph()) << name;
      EXPECT_LT(o.slack_lower(), o.slack_upper()) << name;
    }
    EXPECT_NE(std::find(DesignMethodNames().begin(), DesignMethodNames().end(), name), DesignMethodNames().end());
  }
  const std::vector<std::string> torque = {"max_torque_Nm", "horizon_s",  "samples",
                                           "torque_constraint", "max_peaks", "aggregation_rho"};
  const auto with_torque = [&](std::vector<std::string> keys) {
    keys.insert(keys.end(), torque.begin(), torque.end());
    return keys;
  };
  EXPECT_EQ(FormulationKeys(ObjectiveNamed("min_norm")),
            with_torque({"gain_bound", "constraints", "reference_gains", "weights", "min_decay_rate_per_s", "min_damping_ratio",
                         "omega_windows_rad_s"}));
  // max_decay's s replaces sigma_min: min_decay_rate_per_s is not read.
  EXPECT_EQ(FormulationKeys(ObjectiveNamed("max_decay")), with_torque({"gain_bound", "constraints"}));
  // An added block brings its keys.
  std::vector<std::string> with_bandwidth = with_torque({"gain_bound", "constraints"});
  with_bandwidth.push_back("max_natural_frequency_rad_s");
  EXPECT_EQ(FormulationKeys(ObjectiveNamed("max_decay"), {"bandwidth"}), with_bandwidth);
  EXPECT_EQ(FormulationKeys(ObjectiveNamed("min_peak_torque")),
            with_torque({"gain_bound", "constraints", "min_decay_rate_per_s", "min_damping_ratio", "omega_windows_rad_s"}));
  // max_damping's s replaces beta_min: min_damping_ratio is not read.
  EXPECT_EQ(FormulationKeys(ObjectiveNamed("max_damping")),
            with_torque({"gain_bound", "constraints", "min_decay_rate_per_s", "omega_windows_rad_s"}));
  EXPECT_TRUE(HoldsAsConstraint(ObjectiveNamed("max_decay"), "torque"));
  EXPECT_FALSE(HoldsAsConstraint(ObjectiveNamed("max_decay"), "decay"));
  EXPECT_FALSE(HoldsAsConstraint(ObjectiveNamed("max_decay"), "damping"));
  EXPECT_FALSE(HoldsAsConstraint(ObjectiveNamed("min_peak_torque"), "torque"));
}

TEST(FormulationRegistry, AnUnknownNameIsAnErrorThatListsTheRegisteredOnes) {
  try {
    ObjectiveNamed("eigop");
    ADD_FAILURE() << "eigop is not an optimization";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "design.method: 'eigop' is not an optimization method (min_norm, max_decay, min_peak_torque, max_damping, max_smoothed_decay)");
  }
  EXPECT_THROW(ConstraintBlockNamed("margins"), std::invalid_argument);
  FormulationOptions o;
  o.objective = "max_decy";
  std::string error;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_EQ(error.rfind("method: 'max_decy' is not an optimization method", 0), 0u) << error;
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
  const DesignJobResult r = RunDesignJob(model, ReportDesign("min_peak_torque", "LD_SLSQP"));
  ASSERT_TRUE(r.success) << r.message;
  ASSERT_TRUE(r.has_gains && r.verified);
  EXPECT_LT(r.constraint_violation, 1e-6);
  for (double beta : r.closed_loop.damping_ratios) EXPECT_GE(beta, 0.1 - 1e-6);
  // The report's design needs 29.3 Nm from this state; the best before the
  // design engine was COBYLA's 20.27 Nm at its evaluation cap. 20.3 Nm is
  // the target (design/gain-design.md has the measured value).
  EXPECT_LE(r.linear.peak_torque_Nm, 20.3);
  EXPECT_NEAR(r.objective, r.linear.peak_torque_Nm, 1e-3 * r.objective);  // fine grid vs integrator output
  // Start 0 is the report's design (the EIGOP 10 % start).
  EXPECT_GT(r.starts.at(0).objective_at_start, 29.0);
}

// max_damping (the objective added as design/architecture.md's example):
// the report's EIGOP 10 % design is feasible here (29.3 Nm from this
// state), so the best least damping ratio inside 30 Nm is at least 0.1;
// measured 0.172 (design/gain-design.md).
TEST(DesignJob, MaxDampingRaisesTheLeastDampingRatioInsideThirtyNewtonMetres) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  const DesignJobResult r = RunDesignJob(model, ReportDesign("max_damping", "LD_SLSQP"));
  ASSERT_TRUE(r.success) << r.message;
  ASSERT_TRUE(r.has_gains && r.verified);
  EXPECT_LT(r.constraint_violation, 1e-6);
  // The objective is the least damping ratio of the closed loop, here from
  // eigenvalues of the loop assembled by hand (-Re/|lambda| of each complex
  // pair, 1 for a real eigenvalue). The budget: the eigenvalues' rounding,
  // about 1e-15 x cond ~ 1e-12 relative; 1e-9 leaves room for it and fails
  // a least ratio off by a digit in the ninth place.
  const Eigen::VectorXcd lambda =
      HandAssembledClosedLoopEigenvalues(Linearize(model, M_PI / 2), model.normalization_kgm2() * r.gains_report);
  double least = 1.0;
  for (const std::complex<double>& l : lambda) {
    least = std::min(least, std::abs(l.imag()) > 1e-9 * std::abs(l) ? -l.real() / std::abs(l) : 1.0);
  }
  EXPECT_NEAR(r.objective, least, 1e-9);
  EXPECT_GT(r.objective, 0.15);
  EXPECT_GE(r.closed_loop.slowest_decay_rate_per_s, 0.01 - 1e-6);  // sigma_min still holds
  // The integrator's linear response against the re-check's fine grid:
  // inside u_max to the re-check's 1e-6 and its sampling.
  EXPECT_LE(r.linear.peak_torque_Nm, 30.0 * (1.0 + 1e-4));
}

// The bandwidth block (the block added as design/architecture.md's
// example): every closed-loop eigenvalue inside omega_max, checked on the
// design's own modal analysis. 9.6 rad/s binds: the start (the report's
// EIGOP design) and the design without the block (9.88, gain-design.md)
// have their fastest mode above it, so the block must pull it in.
TEST(DesignJob, BandwidthHoldsEveryClosedLoopEigenvalueInsideOmegaMax) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  DesignJobInput in = ReportDesign("max_decay", "LD_SLSQP");
  in.formulation.objective = "max_decay";
  in.formulation.constraints = {"bandwidth"};
  in.formulation.max_natural_frequency_rad_s = 9.6;
  const DesignJobResult r = RunDesignJob(model, in);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_LT(r.constraint_violation, 1e-6);
  const auto largest_of = [](const std::vector<std::complex<double>>& eigenvalues) {
    double largest = 0.0;
    for (const std::complex<double>& l : eigenvalues) largest = std::max(largest, std::abs(l));
    return largest;
  };
  const DesignPlant plant{Linearize(model, in.pitch_angle_rad), model.normalization_kgm2()};
  EXPECT_GT(largest_of(AnalyzeClosedLoop(plant, r.starts.at(0).initial_gains).eigenvalues), 9.6);
  EXPECT_LE(largest_of(r.closed_loop.eigenvalues), 9.6 * (1.0 + 1e-6));
  EXPECT_LE(r.linear.peak_torque_Nm, 30.0 * (1.0 + 1e-4));
}

// A solver that stops on its budget is not converged, whatever its iterate.
TEST(DesignJob, ABudgetStopIsNotConvergence) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  DesignJobInput in = ReportDesign("min_peak_torque", "LN_COBYLA");
  in.starts = 1;
  in.solver.max_evaluations = 20;
  const DesignJobResult r = RunDesignJob(model, in);
  EXPECT_EQ(r.termination, DesignTermination::kBudgetExhausted) << r.message;
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.solver_termination, "MAXEVAL_REACHED");
}

// A start whose closed loop cannot be evaluated is start_failed with its
// reason; the other starts still run.
TEST(DesignJob, AStartThatCannotBeEvaluatedIsStartFailed) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  DesignJobInput in = ReportDesign("min_peak_torque", "LD_SLSQP");
  in.starts = 1;
  // A strongly unstable start (Re lambda = +6.46 1/s): its torque
  // overflows a double within the 120 s horizon (exp(775)), so it has no
  // objective to start from.
  in.initial_gains = Vector8d::Constant(-10.0);
  (*in.initial_gains)(3) = 10.0;
  const DesignJobResult r = RunDesignJob(model, in);
  ASSERT_EQ(r.starts.size(), 1u);
  EXPECT_EQ(r.starts[0].termination, DesignTermination::kStartFailed);
  EXPECT_FALSE(r.starts[0].message.empty());
  EXPECT_EQ(r.termination, DesignTermination::kStartFailed) << r.message;
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.has_gains);
}

TEST(DesignJob, MaxDecayStaysInsideThirtyNewtonMetres) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  const DesignJobResult r = RunDesignJob(model, ReportDesign("max_decay", "LN_COBYLA"));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_LE(r.linear.peak_torque_Nm, 30.0);
  EXPECT_FALSE(r.nonlinear.saturated);
  // The decay of the design's gains by the loop assembled by hand (budget:
  // the eigenvalues' rounding, ~1e-12 relative).
  const double decay = (-HandAssembledClosedLoopEigenvalues(Linearize(model, M_PI / 2),
                                                            model.normalization_kgm2() * r.gains_report)
                             .real())
                           .minCoeff();
  EXPECT_NEAR(r.closed_loop.slowest_decay_rate_per_s, decay, 1e-9);
  // A regression pin of this library's LN_COBYLA multi-start: 0.20387 1/s
  // (results/benchmarks.md, the same in every repetition), reached by one
  // start of the 16 (start 5; the next best 0.1742, the rest 0.118-0.154;
  // SLSQP reaches 0.3937, so it is no optimum). The budget: the printed
  // digits (5e-6) and a different floating-point path through COBYLA's
  // 20852 evaluations on another build, 1 % (0.002). A lost best start
  // (-15 %) fails it, a misreported decay the route by hand above; the old
  // check (> 0.05; the report's design decays at 0.0239 1/s) passed both.
  EXPECT_NEAR(decay, 0.20387, 0.002);
}

TEST(DesignJob, MinNormRespectsAFrequencyWindow) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  // The start misses the window: SLSQP ends ROUNDOFF_LIMITED looking for a
  // feasible point, Ipopt's restoration phase finds one.
  DesignJobInput in = ReportDesign("min_norm", "ipopt");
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
  DesignJobInput in = ReportDesign("max_decay", "LD_SLSQP");
  in.starts = 8;  // the given start, the five EIGOP-family starts, two random ones
  in.seed = 7;
  in.threads = 1;
  const DesignJobResult one = RunDesignJob(model, in);
  in.threads = 2;
  const DesignJobResult two = RunDesignJob(model, in);
  ASSERT_EQ(one.starts.size(), 8u);
  ASSERT_EQ(two.starts.size(), 8u);
  for (int k = 0; k < 8; ++k) {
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
