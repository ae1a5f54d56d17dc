// Systems of any size (linear/state_space.h, linear/frequency_response.h):
// the closed loop and the broken loop by name, each against an independent
// route (the 4-DOF and FE state matrices built by hand; the return
// difference det(sI - A_cl) = det(sI - A_L) (1 + L) / (1 + L(inf)); the
// closed-loop response from the open-loop ones); TB05AD's response against
// a dense complex LU; the margins of any plant and controller against the
// 4-DOF state feedback's and against a dense grid.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>

#include <Eigen/Dense>

#include "design/controller.h"
#include "fe/fe_analysis.h"
#include "linear/frequency_response.h"
#include "linear/linearization.h"
#include "linear/state_space.h"
#include "model/antenna_model.h"
#include "report_values.h"
#include "robust/loop_margins.h"

namespace antenna {
namespace {

using Complex = std::complex<double>;

DesignPlant Plant() {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  return {Linearize(model, M_PI / 2), model.normalization_kgm2()};
}
Vector8d Tau2() { return Vector8d(testing_values::ReportTau2Deviation().data()); }

std::vector<std::string> Names(const std::string& prefix, int n) {
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i) names.push_back(prefix + std::to_string(i));
  return names;
}

// A random system with the given sizes and names; A shifted to be stable.
StateSpaceSystem RandomSystem(int n, int m, int p, std::mt19937* rng, const std::string& tag) {
  std::normal_distribution<double> normal;
  auto random = [&](int r, int c) {
    Eigen::MatrixXd x(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) x(i, j) = normal(*rng);
    return x;
  };
  StateSpaceSystem s;
  s.a = random(n, n) - 3.0 * std::sqrt(static_cast<double>(n)) * Eigen::MatrixXd::Identity(n, n);
  s.b = random(n, m);
  s.c = random(p, n);
  s.d = 0.1 * random(p, m);
  s.states = Names(tag + "x", n);
  s.inputs = Names(tag + "u", m);
  s.outputs = Names(tag + "y", p);
  return s;
}

// C (jw I - A)^-1 B + D by a dense complex LU: the route TB05AD avoids.
Eigen::MatrixXcd DenseResponse(const StateSpaceSystem& s, double w) {
  Eigen::MatrixXcd m = (-s.a).cast<Complex>();
  m.diagonal().array() += Complex(0.0, w);
  return s.c.cast<Complex>() * m.partialPivLu().solve(s.b.cast<Complex>()) + s.d.cast<Complex>();
}

Complex Det(const Eigen::MatrixXd& a, Complex s) {
  Eigen::MatrixXcd m = (-a).cast<Complex>();
  m.diagonal().array() += s;
  return m.partialPivLu().determinant();
}

// A modal model of r modes with random frequencies, input and sensors and
// no damping (the identities tested on it are algebraic).
FeModalModel RandomModalModel(int r, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.1, 2.0);
  FeModalModel m;
  m.omega2.resize(r);
  m.damping = Eigen::MatrixXd::Zero(r, r);
  m.input.resize(r);
  m.sensors.resize(4, r);
  for (int i = 0; i < r; ++i) {
    m.omega2(i) = uniform(rng) * (i + 1) * (i + 1);
    m.input(i) = uniform(rng) - 1.0;
    for (int j = 0; j < 4; ++j) m.sensors(j, i) = uniform(rng) - 1.0;
  }
  return m;
}

TEST(StateSpace, FrequencyResponseMatchesADenseSolve) {
  std::mt19937 rng(7);
  const StateSpaceSystem s = RandomSystem(30, 2, 3, &rng, "");
  const FrequencyResponse g(s);
  for (double w : {1e-3, 0.1, 1.0, 3.7, 40.0, 1e3}) {
    const Eigen::MatrixXcd dense = DenseResponse(s, w);
    // Both are backward stable; A's condition (about 10 here) times eps
    // times n bounds the difference.
    EXPECT_LT((g.At(w) - dense).norm(), 1e-12 * dense.norm()) << w;
  }
  // No states: G = D.
  StateSpaceSystem d;
  d.a.resize(0, 0);
  d.b.resize(0, 2);
  d.c.resize(1, 0);
  d.d = Eigen::MatrixXd::Constant(1, 2, 2.5);
  d.inputs = {"a", "b"};
  d.outputs = {"y"};
  EXPECT_EQ(FrequencyResponse(d).At(3.0)(0, 1), Complex(2.5, 0.0));
}

TEST(StateSpace, FrequencyResponseRefusesAnEigenvalue) {
  StateSpaceSystem s;
  s.a.resize(2, 2);
  s.a << 0.0, 1.0, -4.0, 0.0;  // poles +-2j
  s.b = Eigen::MatrixXd::Zero(2, 1);
  s.b(1, 0) = 1.0;
  s.c = Eigen::MatrixXd::Identity(1, 2);
  s.d = Eigen::MatrixXd::Zero(1, 1);
  s.states = {"x", "v"};
  s.inputs = {"u"};
  s.outputs = {"y"};
  const FrequencyResponse g(s);
  EXPECT_THROW(g.At(2.0), std::domain_error);
  // 1 / (4 - w^2) away from it.
  EXPECT_NEAR(g.Scalar(1.0).real(), 1.0 / 3.0, 1e-15);
}

TEST(StateSpace, FourDofClosedLoopByTwoRoutes) {
  const DesignPlant plant = Plant();
  const Vector8d g = Tau2();
  const StateSpaceSystem cl =
      Feedback(DesignPlantSystem(plant), StateFeedbackController(plant.normalization_kgm2 * g));
  const Matrix8d expected = plant.ClosedLoopMatrix(g);
  EXPECT_LT((cl.a - expected).norm(), 1e-13 * expected.norm());
  EXPECT_EQ(cl.inputs.size(), 0u);  // the motor is driven; no other input
  EXPECT_EQ(cl.outputs, DesignStateNames());
  // A controller of some states, in another order, by name.
  StateSpaceSystem k = StateFeedbackController(plant.normalization_kgm2 * g);
  k.inputs = {"th2_rad", "th1_rad", "th3_minus_alpha_rad", "th4_rad",
              "th1_rate_rad_s", "th2_rate_rad_s", "th3_rate_rad_s", "th4_rate_rad_s"};
  std::swap(k.d(0, 0), k.d(0, 1));
  EXPECT_LT((Feedback(DesignPlantSystem(plant), k).a - expected).norm(), 1e-13 * expected.norm());
  EXPECT_LT((ClosedLoopStateMatrix(plant, k) - expected).norm(), 1e-13 * expected.norm());
}

TEST(StateSpace, FeClosedLoopIsTheModalStateMatrix) {
  // 12 modes with a diagonal damping (the identity is algebraic).
  const int r = 12;
  FeModalModel m = RandomModalModel(r, 3);
  for (int i = 0; i < r; ++i) m.damping(i, i) = 0.01 * (1.0 + 0.1 * i);
  Vector8d k;
  k << 3.0, -1.0, 2.0, 0.5, 1.5, 0.2, -0.7, 0.1;
  const StateSpaceSystem cl = Feedback(FeModalSystem(m), StateFeedbackController(k));
  const Eigen::MatrixXd expected = ModalStateMatrix(m, &k);
  EXPECT_LT((cl.a - expected).norm(), 1e-14 * expected.norm());
  EXPECT_EQ(cl.num_states(), 2 * r);
  EXPECT_EQ(FeModalSystem(m).states[static_cast<size_t>(r)], "eta1_rate");
}

TEST(StateSpace, FeModalSystemResponseBySecondOrderSolve) {
  // The first-order system against the modal equations solved at each
  // frequency: eta = (Omega^2 - w^2 I + j w D_r)^-1 beta, Theta = S_r eta,
  // Theta' = j w Theta.
  const int r = 9;
  FeModalModel m = RandomModalModel(r, 4);
  m.damping = 0.02 * Eigen::MatrixXd::Identity(r, r);
  m.damping(0, 1) = m.damping(1, 0) = 0.005;  // a coupled D_r
  const FrequencyResponse g(FeModalSystem(m));
  for (double w : {0.03, 0.7, 2.5, 11.0}) {
    Eigen::MatrixXcd z = m.damping.cast<Complex>() * Complex(0.0, w);
    z.diagonal() += (m.omega2.array() - w * w).matrix().cast<Complex>();
    const Eigen::VectorXcd theta = m.sensors.cast<Complex>() * z.partialPivLu().solve(m.input.cast<Complex>());
    Eigen::VectorXcd expected(8);
    expected << theta, Complex(0.0, w) * theta;
    EXPECT_LT((g.At(w).col(0) - expected).norm(), 1e-12 * expected.norm()) << w;
  }
}

TEST(StateSpace, DynamicControllerWithFeedthroughByTheReturnDifference) {
  std::mt19937 rng(11);
  StateSpaceSystem plant = RandomSystem(7, 2, 4, &rng, "p");  // input pu0 driven, pu1 a disturbance
  StateSpaceSystem k = RandomSystem(3, 2, 1, &rng, "k");
  k.inputs = {"py3", "py1"};  // measured outputs, by name
  k.outputs = {"pu0"};
  const StateSpaceSystem cl = Feedback(plant, k);
  const StateSpaceSystem loop = LoopAtInput(plant, k);
  ASSERT_EQ(cl.num_states(), 10);
  EXPECT_EQ(cl.inputs, std::vector<std::string>{"pu1"});
  const FrequencyResponse l(loop);
  const Complex l_inf = loop.d(0, 0);
  for (Complex s : {Complex(0.3, 1.1), Complex(-0.2, 4.0), Complex(2.0, -0.5)}) {
    // L at a complex s (not only jw) by a dense solve.
    Eigen::MatrixXcd m = (-loop.a).cast<Complex>();
    m.diagonal().array() += s;
    const Complex ls = (loop.c.cast<Complex>() * m.partialPivLu().solve(loop.b.cast<Complex>()))(0, 0) + l_inf;
    const Complex lhs = Det(cl.a, s), rhs = Det(loop.a, s) * (1.0 + ls) / (1.0 + l_inf);
    EXPECT_LT(std::abs(lhs - rhs), 1e-10 * std::abs(lhs)) << s;
  }
  // The closed loop's response from the disturbance to the outputs, from
  // the open-loop responses: u = K S (G_w w + G_e u).
  const FrequencyResponse gp(plant), gk(k), gcl(cl);
  for (double w : {0.05, 0.8, 6.0}) {
    const Eigen::MatrixXcd p = gp.At(w), kk = gk.At(w);
    Eigen::MatrixXcd select = Eigen::MatrixXcd::Zero(2, 4);
    select(0, 3) = 1.0;
    select(1, 1) = 1.0;
    const Complex ksge = (kk * select * p.col(0))(0, 0);
    const Eigen::VectorXcd u = (kk * select * p.col(1)) / (1.0 - ksge);
    const Eigen::VectorXcd expected = p.col(1) + p.col(0) * u(0);
    EXPECT_LT((gcl.At(w).col(0) - expected).norm(), 1e-11 * expected.norm()) << w;
    // And L = -K S G_e.
    EXPECT_LT(std::abs(l.Scalar(w) + ksge), 1e-12 * std::abs(ksge)) << w;
  }
}

TEST(StateSpace, SignalsThatDoNotConnectAreRefused) {
  std::mt19937 rng(5);
  const StateSpaceSystem plant = RandomSystem(3, 1, 2, &rng, "p");
  StateSpaceSystem k = RandomSystem(0, 1, 1, &rng, "k");
  k.inputs = {"py5"};
  k.outputs = {"pu0"};
  EXPECT_THROW(Feedback(plant, k), std::invalid_argument);
  k.inputs = {"py0"};
  k.outputs = {"torque"};
  EXPECT_THROW(LoopAtInput(plant, k), std::invalid_argument);
  StateSpaceSystem twice = plant;
  twice.outputs = {"py0", "py0"};
  std::string error;
  EXPECT_FALSE(twice.IsValid(&error));
  EXPECT_EQ(error, "output py0 is named twice");
}

TEST(StateSpace, MarginsOfADynamicRealisationEqualTheStaticOnes) {
  // The state feedback realised with a controller state that neither sees
  // nor drives anything (x_k' = -x_k): L(s), and so every margin, is the
  // same; the closed loop has one more (stable) eigenvalue.
  const DesignPlant plant = Plant();
  const Vector8d g = testing_values::ReportGainVector();
  const LoopMargins fixed = ComputeLoopMargins(plant, g);
  StateSpaceSystem k = StateFeedbackController(plant.normalization_kgm2 * g);
  k.a = -Eigen::MatrixXd::Identity(1, 1);
  k.b = Eigen::MatrixXd::Zero(1, 8);
  k.c = Eigen::MatrixXd::Zero(1, 1);
  k.states = {"idle"};
  const LoopMargins dynamic = ComputeLoopMargins(DesignPlantSystem(plant), k);
  ASSERT_TRUE(fixed.closed_loop_stable);
  ASSERT_TRUE(dynamic.closed_loop_stable);
  EXPECT_NEAR(dynamic.gain_margin, fixed.gain_margin, 1e-10 * fixed.gain_margin);
  EXPECT_NEAR(dynamic.phase_margin_deg, fixed.phase_margin_deg, 1e-9);
  EXPECT_NEAR(dynamic.disk_alpha, fixed.disk_alpha, 1e-10);
  EXPECT_NEAR(dynamic.stability_margin, fixed.stability_margin, 1e-10);
}

TEST(StateSpace, FeMarginAgainstADenseGrid) {
  // A damped 20-mode modal model with a stabilising state feedback: the
  // stability margin min_w |1 + L(jw)| found by the grid and refinement
  // against 20,000 frequencies of a dense solve (the refined minimum can
  // only lie at or below the dense grid's).
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> uniform(0.2, 1.0);
  FeModalModel m;
  const int r = 20;
  m.omega2.resize(r);
  m.input.resize(r);
  m.sensors.resize(4, r);
  for (int i = 0; i < r; ++i) {
    m.omega2(i) = std::pow(0.5 * (i + 1), 2) * uniform(rng);
    m.input(i) = 0.3 * (uniform(rng) - 0.6);
    for (int j = 0; j < 4; ++j) m.sensors(j, i) = uniform(rng) - 0.6;
  }
  m.damping = (2.0 * 0.05 * m.omega2.array().sqrt()).matrix().asDiagonal();
  Vector8d k;
  k << 0.2, 0.1, 0.3, 0.0, 0.4, 0.1, 0.5, 0.0;
  const StateSpaceSystem plant = FeModalSystem(m);
  const StateSpaceSystem controller = StateFeedbackController(k);
  const LoopMargins margins = ComputeLoopMargins(plant, controller);
  ASSERT_TRUE(margins.closed_loop_stable);
  const StateSpaceSystem loop = LoopAtInput(plant, controller);
  double dense = 1e300;
  for (int i = 0; i < 20000; ++i) {
    const double w = 1e-3 * std::pow(1e6, i / 19999.0);
    dense = std::min(dense, std::abs(1.0 + DenseResponse(loop, w)(0, 0)));
  }
  EXPECT_LE(margins.stability_margin, dense * (1.0 + 1e-12));
  // The dense grid's spacing (h = 6.9e-4 in ln w) bounds how far above the
  // minimum it can lie: second order, h^2/8 times the curvature in ln w,
  // which a 5 % damped resonance makes up to 1/zeta^2 = 400: 2.4e-5.
  EXPECT_GT(margins.stability_margin, dense * (1.0 - 2.4e-5));
}

TEST(StateSpace, MarginsReachTheFastestModeOfTheLoop) {
  // G(s) = 1/(s + 1) + r/(s^2 + 2 zeta w0 s + w0^2), a 0.1 % damped mode at
  // 3,000 rad/s whose peak (r / (2 zeta w0^2) = 10) lifts |L| = |G| / 2
  // through 1 twice near w0, far above the grid's default end of 1,000
  // rad/s (an FE mast has modes to 12,000 rad/s). Both gain crossovers and
  // their phase margins against the closed form of L, bisected in the test.
  const double w0 = 3000.0, zeta = 1e-3, r = 20.0 * zeta * w0 * w0;
  StateSpaceSystem plant;
  plant.a = Eigen::MatrixXd::Zero(3, 3);
  plant.a(0, 0) = -1.0;
  plant.a(1, 2) = 1.0;
  plant.a(2, 1) = -w0 * w0;
  plant.a(2, 2) = -2.0 * zeta * w0;
  plant.b = Eigen::MatrixXd::Zero(3, 1);
  plant.b(0, 0) = 1.0;
  plant.b(2, 0) = 1.0;
  plant.c = Eigen::MatrixXd::Zero(1, 3);
  plant.c(0, 0) = 1.0;
  plant.c(0, 1) = r;
  plant.d = Eigen::MatrixXd::Zero(1, 1);
  plant.states = {"x1", "x2", "x3"};
  plant.inputs = {"u"};
  plant.outputs = {"y"};
  StateSpaceSystem controller;  // u = -y / 2
  controller.a = Eigen::MatrixXd::Zero(0, 0);
  controller.b = Eigen::MatrixXd::Zero(0, 1);
  controller.c = Eigen::MatrixXd::Zero(1, 0);
  controller.d = Eigen::MatrixXd::Constant(1, 1, -0.5);
  controller.inputs = {"y"};
  controller.outputs = {"u"};
  const LoopMargins m = ComputeLoopMargins(plant, controller);
  ASSERT_TRUE(m.closed_loop_stable);
  const auto loop = [&](double w) {
    const std::complex<double> s(0.0, w);
    return 0.5 * (1.0 / (s + 1.0) + r / (s * s + 2.0 * zeta * w0 * s + w0 * w0));
  };
  const auto bisect = [&](double lo, double hi) {  // |L| = 1 in [lo, hi]
    const bool lo_above = std::abs(loop(lo)) > 1.0;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      ((std::abs(loop(mid)) > 1.0) == lo_above ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  // |L| = 1 below and above w0 (the peak is 5 at w0).
  const double below = bisect(0.9 * w0, w0), above = bisect(w0, 1.1 * w0);
  ASSERT_EQ(m.phase_margins.size(), 2u);
  EXPECT_NEAR(m.phase_margins[0].first / below, 1.0, 1e-9);
  EXPECT_NEAR(m.phase_margins[1].first / above, 1.0, 1e-9);
  for (const auto& [w, pm] : m.phase_margins) {
    double expected = 180.0 + std::arg(loop(w)) * 180.0 / 3.141592653589793;
    if (expected > 180.0) expected -= 360.0;
    EXPECT_NEAR(pm, expected, 1e-6) << w;
  }
  // Asked to stop at 1,000 rad/s, the grid still reaches 10 w0.
  LoopMarginOptions o;
  o.max_frequency_rad_s = 1e3;
  EXPECT_EQ(ComputeLoopMargins(plant, controller, o).phase_margins.size(), 2u);
}

}  // namespace
}  // namespace antenna
