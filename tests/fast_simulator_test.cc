// The simulator's fast path (issue 12, part 1; design/performance.md): the
// trigonometric series of M(q) against the Jet path, the closed-form 4x4
// solve against Eigen's LLT, the DOP853 tableau against its order
// conditions and its solution against closed forms, and the whole maneuver
// against the previous integrator and right-hand side.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "dynamics/lagrange.h"
#include "dynamics/mass_matrix_series.h"
#include "sim/dop853.h"
#include "sim/dop853_tableau.h"
#include "sim/simulation.h"
#include "sim/torque_profile.h"

namespace antenna {
namespace {

const ModelVariant kVariants[] = {ModelVariant::kReport1992, ModelVariant::kConsistent};

double MaxAbs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

TEST(MassMatrixSeries, EqualsTheJetPathAtRandomStates) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-2.0, 2.0);
  for (ModelVariant v : kVariants) {
    const AntennaModel model(SystemParameters{}, v);
    const MassMatrixSeries series(model);
    // Both variants: sin Phi and sin Psi only ((3.15) has no other term).
    EXPECT_EQ(series.terms().size(), 2u) << ToString(v);
    EXPECT_LE(series.representation_error(), MassMatrixSeries::kRepresentationTolerance);
    for (int k = 0; k < 200; ++k) {
      Eigen::Vector4d q, qd;
      for (int i = 0; i < 4; ++i) {
        q(i) = angle(rng);
        qd(i) = rate(rng);
      }
      const LagrangeTerms jet = EvaluateLagrangeTerms(model, q, qd);
      const LagrangeTerms fast = series.Terms(q, qd);
      // M to rounding of its largest entry (the fit's coefficients carry
      // about 1e-16 relative error each).
      EXPECT_LE(MaxAbs(fast.mass - jet.mass), 1e-13 * MaxAbs(jet.mass)) << ToString(v);
      // h is quadratic in q' and built from dM/dq; its scale is |dM| |q'|^2.
      const double h_scale = MaxAbs(jet.mass) * qd.squaredNorm();
      EXPECT_LE((fast.velocity_terms - jet.velocity_terms).cwiseAbs().maxCoeff(), 1e-13 * h_scale)
          << ToString(v);
      const Eigen::Vector4d a_jet = Accelerations(model, q, qd, 12.5, 0.3);
      const Eigen::Vector4d a_fast = SeriesAccelerations(model, series, q, qd, 12.5, 0.3);
      EXPECT_LE((a_fast - a_jet).norm(), 1e-11 * (1.0 + a_jet.norm())) << ToString(v);
    }
  }
}

TEST(MassMatrixSeries, FindsThePhiAndPsiTermsOfTheCoefficientForm) {
  // report-1992's M(q) is (3.34): the sin Phi part of M(0,1) is m L^3 C8.
  const SystemParameters p;
  const AntennaModel model(p, ModelVariant::kReport1992);
  const MassMatrixSeries series(model);
  const KineticEnergyCoefficients& c = model.listing_coefficients();
  for (const auto& t : series.terms()) {
    ASSERT_TRUE(t.sine);
    if (t.angle == "Phi") {
      EXPECT_NEAR(t.coefficient(0, 1), c.c[8] * c.normalization_kgm2, 1e-12 * c.c[8] * c.normalization_kgm2);
    } else {
      ASSERT_EQ(t.angle, "Psi");
      EXPECT_NEAR(t.coefficient(1, 3), c.c[17] * c.normalization_kgm2, 1e-12 * c.c[17] * c.normalization_kgm2);
    }
  }
}

TEST(SolveSymmetricPositiveDefinite4, EqualsEigenLltAndRefusesIndefinite) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    Eigen::Matrix4d a;
    for (int i = 0; i < 16; ++i) a(i) = n(rng);
    const Eigen::Matrix4d m = a * a.transpose() + 0.1 * Eigen::Matrix4d::Identity();
    const Eigen::Vector4d b(n(rng), n(rng), n(rng), n(rng));
    Eigen::Vector4d x;
    ASSERT_TRUE(SolveSymmetricPositiveDefinite4(m, b, &x));
    const Eigen::Vector4d ref = m.llt().solve(b);
    // Both backward stable; the condition number bounds the difference.
    const double cond = 1.0 / m.llt().rcond();
    EXPECT_LE((x - ref).norm(), 1e-14 * cond * ref.norm());
  }
  Eigen::Matrix4d indefinite = Eigen::Matrix4d::Identity();
  indefinite(2, 2) = -1.0;
  Eigen::Vector4d x(7, 7, 7, 7);
  EXPECT_FALSE(SolveSymmetricPositiveDefinite4(indefinite, Eigen::Vector4d::Ones(), &x));
  EXPECT_EQ(x, Eigen::Vector4d(7, 7, 7, 7));
}

// sum_i b_i c_i^(k-1) = 1/k for k = 1..8 (the quadrature conditions of an
// order-8 method), the row sums of A are c, the 3rd-order weights meet
// their conditions for k = 1..3, the 5th-order error weights sum to zero, and
// the continuous extension's stages have row sums c as well.
TEST(Dop853, TableauMeetsItsOrderConditions) {
  using namespace dop853;
  for (int i = 0; i < kExtendedStages; ++i) {
    double row = 0.0;
    for (int j = 0; j < i; ++j) row += kA[i][j];
    const double c = i == kStages ? 1.0 : kC[i];
    EXPECT_NEAR(row, c, 1e-14) << "row " << i;
  }
  for (int k = 1; k <= 8; ++k) {
    double q = 0.0;
    for (int j = 0; j < kStages; ++j) q += kA[kStages][j] * std::pow(kC[j], k - 1);
    EXPECT_NEAR(q, 1.0 / k, 1e-14) << "quadrature order " << k;
  }
  // b^T A c = 1/6 (a tree of order 3) exercises the inner coefficients.
  double bac = 0.0;
  for (int i = 0; i < kStages; ++i)
    for (int j = 0; j < i; ++j) bac += kA[kStages][i] * kA[i][j] * kC[j];
  EXPECT_NEAR(bac, 1.0 / 6.0, 1e-14);
  for (int k = 1; k <= 3; ++k) {
    double q = 0.0;
    for (int j = 0; j < kStages; ++j) q += (kA[kStages][j] - kE3Minus[j]) * std::pow(kC[j], k - 1);
    // e3 = b - bhat3: b meets these conditions, so e3 sums to 1/k - 1/k = 0.
    EXPECT_NEAR(q, 0.0, 1e-14) << "e3 order " << k;
  }
  double e5 = 0.0;
  for (int j = 0; j < kStages; ++j) e5 += kE5[j];
  EXPECT_NEAR(e5, 0.0, 1e-14);
}

// x'' = -w^2 x: the step's end and the dense output between steps against
// the closed form, and eighth-order convergence of a fixed step.
TEST(Dop853, SolvesTheHarmonicOscillatorAtTheMethodsOrder) {
  const double w = 3.0;
  const OdeSystem system = [w](const State& x, State& dx, double) {
    dx = {};
    dx[0] = x[4];
    dx[4] = -w * w * x[0];
    dx[1] = x[5];
    dx[5] = -x[1];
  };
  std::vector<double> times;
  for (int i = 0; i <= 200; ++i) times.push_back(0.05 * i + 0.0123 * (i > 0 && i < 200));
  State x{};
  x[0] = 1.0;
  x[1] = 0.5;
  double worst = 0.0;
  const long steps = IntegrateSegmentDop853<State>(
      system, x, times.begin(), times.end(), 1e-3, 1e-12, 1e-14, 100000,
      [&](const State& s, double t) {
        worst = std::max(worst, std::abs(s[0] - std::cos(w * t)));
        worst = std::max(worst, std::abs(s[4] + w * std::sin(w * t)) / w);
        worst = std::max(worst, std::abs(s[1] - 0.5 * std::cos(t)));
      });
  EXPECT_GT(steps, 10);
  EXPECT_LT(worst, 1e-10);  // tolerance 1e-12 per step, ~1e2 steps, dense output of order 7
  // A fixed step h: segments of one step each (the last step of a segment
  // is clipped to its end; tolerances so loose that none is rejected).
  auto error_with_step = [&](double h) {
    State y{};
    y[0] = 1.0;
    const int n = static_cast<int>(std::lround(2.0 / h));
    for (int i = 0; i < n; ++i) {
      const std::vector<double> one = {i * h, (i + 1) * h};
      const long taken = IntegrateSegmentDop853<State>(system, y, one.begin(), one.end(), h, 1.0, 1.0, 10,
                                                [](const State&, double) {});
      EXPECT_EQ(taken, 1);
    }
    return std::abs(y[0] - std::cos(w * 2.0));
  };
  const double e1 = error_with_step(0.2), e2 = error_with_step(0.1);
  EXPECT_GT(std::log2(e1 / e2), 7.0);
  EXPECT_LT(std::log2(e1 / e2), 9.5);
}

// The integrator on a state of any size: the same 8-state system as a
// fixed-size State and as a DynamicState gives the same numbers, bit for
// bit (one DOP853, one CVODE code, instantiated twice), and a 20-state chain
// of oscillators x_k'' = -w_k^2 x_k (the FE slew's size) meets its closed
// form with every method, the breakpoints and the terminations included.
TEST(Integrator, AnyStateSizeTakesTheSamePathAsTheFixedOne) {
  const OdeSystem fixed = [](const State& x, State& dx, double t) {
    for (int k = 0; k < 4; ++k) {
      dx[k] = x[4 + k];
      dx[4 + k] = -(k + 1.0) * x[k] - 0.01 * x[4 + k] + (t < 1.0 ? 0.3 : -0.2);
    }
  };
  const DynamicOdeSystem dynamic = [&](const DynamicState& x, DynamicState& dx, double t) {
    State xs, ds;
    std::copy(x.begin(), x.end(), xs.begin());
    fixed(xs, ds, t);
    std::copy(ds.begin(), ds.end(), dx.begin());
  };
  const std::vector<double> breaks = {0.0, 1.0, 3.0};
  const std::vector<double> times = OutputTimes(0.0, 3.0, 31, breaks);
  State x0{};
  x0[0] = 0.1;
  x0[6] = -0.2;
  for (IntegratorMethod method : {IntegratorMethod::kDop853, IntegratorMethod::kCvodeAdams,
                                  IntegratorMethod::kDopri5, IntegratorMethod::kBulirschStoerDense}) {
    IntegratorOptions o;
    o.method = method;
    o.relative_tolerance = 1e-10;
    o.absolute_tolerance = 1e-12;
    const IntegrationResult a = Integrate(fixed, x0, times, breaks, o);
    const DynamicIntegrationResult b = Integrate(dynamic, DynamicState(x0.begin(), x0.end()), times, breaks, o);
    ASSERT_TRUE(a.completed() && b.completed()) << ToString(method);
    ASSERT_EQ(a.x.size(), b.x.size());
    EXPECT_EQ(a.stats.rhs_evaluations, b.stats.rhs_evaluations) << ToString(method);
    for (size_t i = 0; i < a.x.size(); ++i) {
      for (int j = 0; j < 8; ++j) ASSERT_EQ(a.x[i][j], b.x[i][j]) << ToString(method) << " t " << a.t[i];
    }
  }
  // 10 oscillators (20 states), w_k = k + 1, from x_k = 1: x_k = cos(w_k t).
  const int m = 10;
  const DynamicOdeSystem chain = [m](const DynamicState& x, DynamicState& dx, double) {
    for (int k = 0; k < m; ++k) {
      dx[k] = x[m + k];
      dx[m + k] = -(k + 1.0) * (k + 1.0) * x[k];
    }
  };
  DynamicState y0(2 * m, 0.0);
  std::fill(y0.begin(), y0.begin() + m, 1.0);
  const std::vector<double> grid = OutputTimes(0.0, 2.0, 21, {1.0});
  for (IntegratorMethod method : {IntegratorMethod::kDop853, IntegratorMethod::kCvodeAdams,
                                  IntegratorMethod::kFehlberg78, IntegratorMethod::kBulirschStoer}) {
    IntegratorOptions o;
    o.method = method;
    o.relative_tolerance = 1e-11;
    o.absolute_tolerance = 1e-13;
    const DynamicIntegrationResult r = Integrate(chain, y0, grid, {1.0}, o);
    ASSERT_TRUE(r.completed()) << ToString(method) << ": " << r.message;
    double worst = 0.0;
    for (size_t i = 0; i < r.t.size(); ++i) {
      ASSERT_EQ(r.x[i].size(), static_cast<size_t>(2 * m));
      for (int k = 0; k < m; ++k) worst = std::max(worst, std::abs(r.x[i][k] - std::cos((k + 1.0) * r.t[i])));
    }
    // rtol 1e-11 per step over ~1e3 steps of the fastest (w = 10)
    // oscillator: 1e-7 holds for every method here (CVODE's Adams is the
    // loosest).
    EXPECT_LT(worst, 1e-7) << ToString(method);
  }
  // A cap on the steps is a typed ending with the outputs before it.
  IntegratorOptions capped;
  capped.max_steps = 3;
  const DynamicIntegrationResult stopped = Integrate(chain, y0, OutputTimes(0.0, 50.0, 2, {}), {}, capped);
  EXPECT_EQ(stopped.termination, IntegrationTermination::kMaxSteps);
  EXPECT_THROW(Integrate(chain, DynamicState{}, grid, {}, IntegratorOptions{}), std::invalid_argument);
}

// The maneuver of the speed target (0 -> tau2 + 70 s, rtol 1e-10, atol 1e-12,
// 301 outputs) on the new default (series right-hand side, dop853) against
// the previous one (Jets, Odeint's dense Bulirsch-Stoer at the same
// tolerances): the final state to 1e-9 relative, the bound.
TEST(FastSimulator, ManeuverReachesThePreviousFinalState) {
  for (ModelVariant v : kVariants) {
    const AntennaModel model(SystemParameters{}, v);
    MotorLaw motor;
    motor.profile = BangBangProfile(30.0, model.RigidAntennaInertia(), M_PI / 2);
    SimulationSetup setup;
    setup.t_end_s = motor.profile.end_time_s() + 70.0;
    setup.output_points = 301;
    setup.integrator.relative_tolerance = 1e-10;
    setup.integrator.absolute_tolerance = 1e-12;
    ASSERT_EQ(setup.integrator.method, IntegratorMethod::kDop853);
    const SimulationResult fast = SimulateNonlinear(model, motor, setup);
    ASSERT_TRUE(fast.integration.completed());

    IntegratorOptions old = setup.integrator;
    old.method = IntegratorMethod::kBulirschStoerDense;
    const OdeSystem jet_system = [&](const State& x, State& dx, double t) {
      const Eigen::Vector4d q(x[0], x[1], x[2], x[3]), qd(x[4], x[5], x[6], x[7]);
      const Eigen::Vector4d qdd = Accelerations(model, q, qd, motor.Torque(t, x), 0.0);
      for (int i = 0; i < 4; ++i) {
        dx[i] = x[4 + i];
        dx[4 + i] = qdd(i);
      }
    };
    const std::vector<double>& breaks = motor.profile.switch_times_s;
    const IntegrationResult reference = Integrate(
        jet_system, setup.x0, OutputTimes(0.0, setup.t_end_s, 301, breaks), breaks, old);
    ASSERT_TRUE(reference.completed());
    ASSERT_EQ(reference.x.size(), fast.integration.x.size());
    const State& a = fast.integration.x.back();
    const State& b = reference.x.back();
    double norm = 0.0, diff = 0.0;
    for (int i = 0; i < 8; ++i) {
      norm = std::max(norm, std::abs(b[i]));
      diff = std::max(diff, std::abs(a[i] - b[i]));
    }
    // Relative to the state's largest component (Theta3 ~ pi/2); the
    // vibration components agree to the same absolute error.
    EXPECT_LE(diff / norm, 1e-9) << ToString(v) << ": " << diff;
    // And every output time, to within the integrators' tolerances.
    double worst = 0.0;
    for (size_t k = 0; k < reference.x.size(); ++k)
      for (int i = 0; i < 8; ++i) worst = std::max(worst, std::abs(fast.integration.x[k][i] - reference.x[k][i]));
    EXPECT_LE(worst, 1e-8) << ToString(v);
    std::printf("%s: final-state difference %.3g (relative %.3g), worst output %.3g; RHS %ld vs %ld\n",
                ToString(v), diff, diff / norm, worst, fast.integration.stats.rhs_evaluations,
                reference.stats.rhs_evaluations);
  }
}

}  // namespace
}  // namespace antenna

namespace antenna {
namespace {

// Every method offered besides fehlberg78 (whose error control fails on this
// problem, design/simulator.md; so does ARKODE's Fehlberg 13-7-8, 2.0e-5 rad
// off, which is why it is not offered) reaches the reference final state of the
// maneuver at rtol 1e-10, and each reports too few steps as max_steps.
TEST(FastSimulator, EveryOfferedMethodAgreesAndReportsTooFewSteps) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  MotorLaw motor;
  motor.profile = BangBangProfile(30.0, model.RigidAntennaInertia(), M_PI / 2);
  SimulationSetup setup;
  setup.t_end_s = motor.profile.end_time_s() + 70.0;
  setup.output_points = 301;
  setup.integrator.relative_tolerance = 1e-10;
  setup.integrator.absolute_tolerance = 1e-12;
  setup.integrator.method = IntegratorMethod::kBulirschStoerDense;
  const State reference = SimulateNonlinear(model, motor, setup).integration.x.back();
  for (IntegratorMethod m : {IntegratorMethod::kDop853, IntegratorMethod::kDopri5,
                             IntegratorMethod::kBulirschStoer, IntegratorMethod::kCvodeAdams}) {
    setup.integrator.method = m;
    setup.integrator.max_steps = 100000;
    const SimulationResult r = SimulateNonlinear(model, motor, setup);
    ASSERT_TRUE(r.integration.completed()) << ToString(m) << ": " << r.integration.message;
    double diff = 0.0;
    for (int i = 0; i < 8; ++i) diff = std::max(diff, std::abs(r.integration.x.back()[i] - reference[i]));
    // Tolerances are per step and each method measures its error its own
    // way; 1e-7 rad is 100 times the worst seen (dopri5) and far below
    // anything the report or a pointing band resolves.
    EXPECT_LT(diff, 1e-7) << ToString(m);
    std::printf("%s: final-state difference %.3g, %ld RHS\n", ToString(m), diff, r.integration.stats.rhs_evaluations);
    setup.integrator.max_steps = 3;
    const SimulationResult few = SimulateNonlinear(model, motor, setup);
    EXPECT_EQ(few.integration.termination, IntegrationTermination::kMaxSteps) << ToString(m);
    EXPECT_FALSE(few.integration.message.empty()) << ToString(m);
  }
}

}  // namespace
}  // namespace antenna
