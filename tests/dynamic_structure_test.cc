// The design engine on a controller with states (design/formulation.h on
// an output-feedback loop, design/output_feedback.h): the measured signals
// through a first-order roll-off, then gains (GainStructure with
// filter_rad_s). The formulation's Jacobians against central differences
// on 9-, 10- and 16-state loops for every objective, and a max_decay
// design checked by an independent route: the realised controller closed
// around the 4-DOF plant as StateSpaceSystems (Feedback), its eigenvalues,
// and its torque by the matrix exponential on a dense grid; the design
// job's roll-off loop assembled by hand from M, C, K, b and the filters.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include "design/controller.h"
#include "design/formulation.h"
#include "design/formulation_registry.h"
#include "design/solve_gain_problem.h"
#include "jobs/design_job.h"
#include "formulation_check.h"
#include "linear/linearization.h"
#include "linear/state_space.h"
#include "model/antenna_model.h"
#include "design_plants.h"

namespace antenna {
namespace {

DesignPlant Plant() { return testing_values::ConsistentPlantAt90(); }
Vector8d Tau2() { return testing_values::Tau2Design(); }

// The collocated design of problems/consistent/max-decay-collocated-30Nm.yaml
// as the start (report units): g3 on th3 - alpha, g7 on the gimbal rate.
Vector8d CollocatedStart() {
  Vector8d g = Vector8d::Zero();
  g(2) = 6.567059194034644e-05;
  g(6) = 0.002994966770596132;
  return g;
}

FormulationOptions Filtered(const std::string& objective, std::vector<std::string> measured, double corner) {
  FormulationOptions o;
  o.objective = objective;
  if (!measured.empty()) {
    o.controller.structure = "measured_states";
    o.controller.measured_states = std::move(measured);
  }
  o.controller.measurement_filter_rad_s = corner;
  o.initial_deviation = Tau2();
  return o;
}

TEST(DynamicStructure, FormulationJacobiansEqualCentralDifferences) {
  struct Case {
    std::vector<std::string> measured;  // empty: all 8 (state_feedback)
    Vector8d start;
    int states;
  };
  Vector8d full = CollocatedStart();
  full(0) = -0.05;
  full(1) = 0.05;
  full(4) = 0.01;
  full(5) = 0.01;
  const std::vector<Case> cases = {
      {{"th3_minus_alpha_rad", "th3_rate_rad_s"}, CollocatedStart(), 10},
      {{"th3_rate_rad_s"}, CollocatedStart(), 9},
      {{}, full, 16},
  };
  for (const Case& k : cases) {
    for (const std::string& objective : ObjectiveNames()) {
      FormulationOptions o = Filtered(objective, k.measured, 20.0);
      o.samples = 41;
      o.horizon_s = 20.0;
      const GainFormulation f(Plant(), o, k.start);
      ASSERT_EQ(f.loop(0).loop.num_states(), k.states);
      std::vector<double> x = f.StartingPoint();
      for (double& v : x) v *= 1.01;  // off the start, where rows are not degenerate
      ExpectDerivativesMatchCentralDifferences(f, x, objective + ", " + std::to_string(k.states) + " states");
    }
  }
}

TEST(DynamicStructure, MaxDecayOfARolledOffCollocatedControllerHoldsOnTheRealisedLoop) {
  const DesignPlant plant = Plant();
  FormulationOptions o = Filtered("max_decay", {"th3_minus_alpha_rad", "th3_rate_rad_s"}, 20.0);
  o.max_torque_Nm = 30.0;
  // A third of the report's tau2 deviation: the start's peak (74 Nm from
  // all of it) then within 30 Nm, so that the start is feasible.
  o.initial_deviation = Tau2() / 3.0;
  const GainFormulation f(plant, o, CollocatedStart());
  SolverOptions s;
  s.max_time_s = 30.0;
  const OptimizationResult r = SolveGainProblem(f, s);
  ASSERT_EQ(r.x.size(), 3u);
  const double decay = r.x[2];  // s [1/s]
  const Eigen::VectorXd p = f.Parameters(r.x.data());
  // The start's own decay (s just met at the start): the design must not be
  // below it.
  EXPECT_GE(decay, f.StartingPoint()[2] - 1e-9);

  // Route 2: the realised controller (2 states) and the plant as systems.
  const StateSpaceSystem k = f.structure().Realize(p);
  ASSERT_EQ(k.num_states(), 2);
  const StateSpaceSystem cl = Feedback(DesignPlantSystem(plant), k);
  const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(cl.a).eigenvalues();
  const double slowest = (-lambda.real()).minCoeff();
  // The decay rows hold every eigenvalue at Re lambda <= -s up to the
  // solver's tolerance (rows of O(1): 1e-7).
  EXPECT_GE(slowest, decay - 1e-6) << "slowest decay " << slowest << ", designed " << decay;

  // The torque from (z0, 0) by the matrix exponential every 0.005 s over
  // the horizon: u = C_k x_k + D_k y, y the two measured states.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(10);
  x.head(8) = o.initial_deviation;
  const Eigen::MatrixXd step = (cl.a * 0.005).exp();
  double peak = 0.0;
  for (int i = 0; i <= 24000; ++i) {
    const double u = (k.c * x.tail(2))(0) + k.d(0, 0) * x(2) + k.d(0, 1) * x(6);
    peak = std::max(peak, std::abs(u));
    x = step * x;
  }
  // The local-reduction rows hold the exact peaks; the grid is within 1e-4
  // of them, the solver's feasibility 1e-6 relative.
  EXPECT_LE(peak, 30.0 * (1.0 + 1e-4)) << "peak " << peak;
  // Measured: 0.02226 1/s (the static collocated design 0.03127 on the same
  // state), 25.5 Nm, the KKT check satisfied.
  EXPECT_TRUE(r.kkt.satisfied);
}

// A roll-off adds phase lag at the modes the gimbal damps: from the static
// optimum, the best decay grows with the corner towards the static design's
// (measured: 0.0101, 0.0272, 0.0302 1/s at 5, 50, 200 rad/s; static 0.0313).
TEST(DynamicStructure, TheRollOffCostsDecayThatAFasterCornerGivesBack) {
  const DesignPlant plant = Plant();
  auto best = [&](double corner) {
    FormulationOptions o = Filtered("max_decay", {"th3_minus_alpha_rad", "th3_rate_rad_s"}, corner);
    o.initial_deviation = Tau2() / 3.0;
    const GainFormulation f(plant, o, CollocatedStart());
    const OptimizationResult r = SolveGainProblem(f, SolverOptions{});
    EXPECT_TRUE(r.kkt.satisfied) << corner;
    return r.x.back();
  };
  const double statics = best(0.0), slow = best(5.0), medium = best(50.0), fast = best(200.0);
  EXPECT_LT(slow, medium);
  EXPECT_LT(medium, fast);
  EXPECT_LT(fast, statics + 1e-9);
  // O(omega / omega_f) from the static design: 1 - 0.0302 / 0.0313 = 3.4 %.
  EXPECT_GT(fast, 0.95 * statics);
}

// The design job on a controller with states: the collocated max_decay
// through a 20 rad/s roll-off from the own maneuver's state. Its starts,
// re-check, closed loop, margins and both maneuver checks are of the
// realised controller (2 filter states, from 0 when the loop closes).
TEST(DynamicStructure, TheDesignJobDesignsAndVerifiesARollOff) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kConsistent);
  DesignJobInput in;
  in.method = "max_decay";
  in.formulation.objective = "max_decay";
  in.formulation.controller.structure = "measured_states";
  in.formulation.controller.measured_states = {"th3_minus_alpha_rad", "th3_rate_rad_s"};
  in.formulation.controller.measurement_filter_rad_s = 20.0;
  in.verification.from_own_maneuver = true;
  in.starts = 4;
  const DesignJobResult r = RunDesignJob(model, in);
  ASSERT_TRUE(r.success) << r.message;
  ASSERT_EQ(r.controller.num_states(), 2);
  // 8 plant and 2 filter eigenvalues, the slowest the objective.
  ASSERT_EQ(r.closed_loop.eigenvalues.size(), 10u);
  // Route 2: the loop assembled here from the physics, not from the
  // library's realisation or Feedback: the plant M q'' + C q' + K q = b u,
  // each measured signal (th3 - alpha, th3') through 20 / (s + 20), and
  // u = -m L^3 (g3 xi1 + g7 xi2) on the filter states xi (controller.h).
  const LinearizedSystem lin = Linearize(model, in.pitch_angle_rad);
  const double norm = model.normalization_kgm2(), corner = 20.0;
  auto loop_by_hand = [&](double g3, double g7) {
    const Eigen::Matrix4d m_inv = lin.mass.inverse();
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(10, 10);
    a.block<4, 4>(0, 4) = Eigen::Matrix4d::Identity();
    a.block<4, 4>(4, 0) = -m_inv * lin.stiffness;
    a.block<4, 4>(4, 4) = -m_inv * lin.damping;
    const Eigen::Vector4d b = m_inv * lin.input;
    a.block<4, 1>(4, 8) = -norm * g3 * b;
    a.block<4, 1>(4, 9) = -norm * g7 * b;
    a(8, 2) = corner;
    a(9, 6) = corner;
    a(8, 8) = a(9, 9) = -corner;
    return a;
  };
  auto decay_by_hand = [&](double g3, double g7) {
    return (-Eigen::EigenSolver<Eigen::MatrixXd>(loop_by_hand(g3, g7)).eigenvalues().real()).minCoeff();
  };
  const double g3 = r.gains_report(2), g7 = r.gains_report(6);
  for (int i : {0, 1, 3, 4, 5, 7}) EXPECT_EQ(r.gains_report(i), 0.0) << i;  // two measured states only
  // The budget: the eigenvalues' rounding, 1e-15 x a condition ~1e3 of a
  // 10x10 loop with entries up to 1e2; 1e-9 fails a decay wrong in its
  // ninth digit.
  const double at_design = decay_by_hand(g3, g7);
  EXPECT_NEAR(at_design, r.objective, 1e-9);
  EXPECT_NEAR(r.closed_loop.slowest_decay_rate_per_s, r.objective, 1e-9);
  // 0.02226 1/s is a regression pin (this library's own design, from a
  // third of tau2; measured 0.0222636, the torque not active: 16.6 Nm), not
  // an independent value; what is independent is that it is a local maximum
  // of the decay of the loop by hand: no step of 1e-3 relative in g3, g7 or
  // both raises it. At a maximum each step loses decay (measured: 2.4e-8 to
  // 6.7e-5 1/s, the least along g3 = g7 down, the ridge of the two slowest
  // eigenvalues); the solver's xtol_rel 1e-8 on the gains leaves at most
  // ~1e-8 x |d decay / d log g| ~ 7e-10 1/s to gain, so a rise above 1e-8
  // 1/s means the design is not at the maximum.
  constexpr double kRegressionPinDecay = 0.02226;  // to its printed digits: +-5e-6
  EXPECT_NEAR(r.objective, kRegressionPinDecay, 5e-6);
  for (const auto& [d3, d7] : std::vector<std::pair<double, double>>{
           {1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}}) {
    EXPECT_LE(decay_by_hand(g3 * (1 + 1e-3 * d3), g7 * (1 + 1e-3 * d7)), at_design + 1e-8)
        << "step (" << d3 << ", " << d7 << ")";
  }
  // The linear maneuver check (the plant and the controller's states
  // integrated together by DOP853) against the loop's matrix exponential
  // at every output time: two routes to u(t).
  const IntegrationResult& traj = r.linear.simulation.integration;
  ASSERT_TRUE(traj.completed());
  ASSERT_EQ(r.linear.simulation.controller_states.size(), traj.t.size());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(10);
  for (int i = 0; i < 8; ++i) x(i) = r.initial_deviation[i];
  double worst = 0.0, peak = 0.0;
  const Eigen::MatrixXd cl_a = loop_by_hand(g3, g7);
  for (size_t i = 0; i < traj.t.size(); ++i) {
    const Eigen::VectorXd xt = (cl_a * traj.t[i]).exp() * x;
    const double u = -norm * (g3 * xt(8) + g7 * xt(9));
    worst = std::max(worst, std::abs(u - r.linear.simulation.torque_Nm[i]));
    peak = std::max(peak, std::abs(u));
  }
  // rtol 1e-11 per step over 120 s: measured 2.5e-8 Nm of 16.6.
  EXPECT_LT(worst, 1e-7 * peak) << worst;
  // The nonlinear check: the 0.2 mrad deviations make it the linear one to
  // second order (measured: 2e-7 Nm apart in the peak).
  EXPECT_NEAR(r.nonlinear.peak_torque_Nm, r.linear.peak_torque_Nm, 1e-4 * r.linear.peak_torque_Nm);
  // The margins are the realised controller's at the motor.
  ASSERT_TRUE(r.margins.has_value());
  EXPECT_TRUE(r.margins->closed_loop_stable);
  EXPECT_GT(20.0 * std::log10(r.margins->disk_gain_margin), 6.0);  // measured 9.5 dB
}

// A frequency window on a loop with a roll-off: the re-check counts the
// oscillatory modes only (the filter's real poles have no frequency), as
// the window rows do. Before, its first window compared with a filter
// pole's 0 rad/s and every such design ended recheck_failed.
TEST(DynamicStructure, AWindowHoldsOnTheOscillatoryModesOfALoopWithARollOff) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kConsistent);
  DesignJobInput in;
  in.method = "max_damping";
  in.formulation.objective = "max_damping";
  in.formulation.controller.structure = "measured_states";
  in.formulation.controller.measured_states = {"th3_minus_alpha_rad", "th3_rate_rad_s"};
  in.formulation.controller.measurement_filter_rad_s = 20.0;
  in.formulation.samples = 1201;
  in.formulation.omega_min_rad_s[0] = 0.3;
  in.verification.from_own_maneuver = true;
  in.starts = 2;
  const DesignJobResult r = RunDesignJob(model, in);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_LE(r.constraint_violation, 1e-6);
  // The lowest oscillatory mode at its window's edge (measured 0.3000000000055 rad/s).
  ASSERT_FALSE(r.closed_loop.oscillatory_omega_rad_s.empty());
  EXPECT_GE(r.closed_loop.oscillatory_omega_rad_s.front(), 0.3 - 1e-6);
  // A window on a mode the loop no longer has (it turned real) misses its
  // lower bound by all of it, in the re-check as in its row.
  MemberMeasures m;
  m.closed_loop.oscillatory_omega_rad_s = {0.5, 1.0, 2.0};
  FormulationOptions o;
  o.omega_min_rad_s[3] = 1.5;
  const ConstraintBlock& windows = ConstraintBlockNamed("windows");
  EXPECT_EQ(windows.Violation(m, o, FormulationMember{}), 1.5);
  EXPECT_EQ(windows.RelativeShortfall(m, o), 1.0);
  m.closed_loop.oscillatory_omega_rad_s.push_back(1.6);
  EXPECT_LT(windows.Violation(m, o, FormulationMember{}), 0.0);
}

// A robust design's set, refinement and dense check take gains: it refuses
// a roll-off rather than check another controller.
TEST(DynamicStructure, ARobustDesignRefusesARollOff) {
  DesignJobInput in;
  in.method = "max_decay";
  in.formulation.objective = "max_decay";
  in.formulation.controller.measurement_filter_rad_s = 20.0;
  std::string error;
  ASSERT_TRUE(in.IsValid(&error)) << error;
  in.robust = RobustDesignOptions{};
  in.robust->refinement_iterations = 0;
  in.robust->check_samples = 0;
  EXPECT_FALSE(in.IsValid(&error));
  EXPECT_EQ(error.rfind("design.measurement_filter_rad_s: a robust design", 0), 0u) << error;
}

}  // namespace
}  // namespace antenna
