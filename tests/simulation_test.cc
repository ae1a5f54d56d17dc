// Section 3 (IVP) and 4.4.1 / 5.5 (IVPC): the simulator.

#include "sim/simulation.h"

#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>
#include <cmath>

#include "dynamics/lagrange.h"
#include "jobs/maneuver_job.h"
#include "jobs/response_job.h"
#include "linear/eigen_analysis.h"
#include "linear/linearization.h"
#include "report_values.h"
#include "sim/rigid_body_loads.h"

namespace antenna {
namespace {

const ModelVariant kVariants[] = {ModelVariant::kReport1992, ModelVariant::kConsistent};

using testing_values::ReportTau2Deviation;

TEST(Simulation, EnergyIsConservedWithoutTorqueAndDamping) {
  for (ModelVariant v : kVariants) {
    const AntennaModel model(SystemParameters{}, v);
    SimulationSetup setup;
    setup.t_end_s = 70.0;
    setup.output_points = 701;
    setup.x0 = ReportTau2Deviation();
    setup.x0[2] += M_PI / 2;
    const SimulationResult r = SimulateNonlinear(model, MotorLaw{}, setup);
    ASSERT_EQ(r.integration.termination, IntegrationTermination::kCompleted);
    double drift = 0.0;
    for (double e : r.energy_J) drift = std::max(drift, std::abs(e - r.energy_J[0]) / r.energy_J[0]);
    // The bound at the default tolerances (the report saw 1 %).
    EXPECT_LT(drift, 1e-8) << ToString(v);
    EXPECT_GT(r.energy_J[0], 0.1);  // a real vibration, not a resting system
  }
}

TEST(Simulation, ManeuverEnergyBalancesTheMotorsWork) {
  for (ModelVariant v : kVariants) {
    const AntennaModel model(SystemParameters{}, v);
    ManeuverJobInput in;
    in.output_points = 601;
    const ManeuverJobResult r = RunManeuverJob(model, in);
    // T + V - W_motor = 0 exactly in theory; the integrator's error is the gap.
    EXPECT_LT(r.energy_balance_error, 1e-9) << ToString(v);
    ASSERT_TRUE(r.relative_energy_drift_after_maneuver.has_value());
    EXPECT_LT(*r.relative_energy_drift_after_maneuver, 1e-8) << ToString(v);
  }
}

TEST(Simulation, NumericalLinearizationEqualsTheFoundationsLinearization) {
  for (ModelVariant v : kVariants) {
    SystemParameters p;
    p.gimbal.stiffness_Nm_per_rad = 2.0e4;
    p.gimbal.damping_Nms_per_rad = 1.0e3;
    const AntennaModel model(p, v);
    const double alpha = M_PI / 2;
    const LinearizedSystem lin = Linearize(model, alpha);
    const Eigen::Matrix<double, 8, 8> s = lin.FirstOrderA().inverse() * lin.FirstOrderB();
    auto f = [&](const Vector8d& x, double u) {
      const Eigen::Vector4d q = x.head<4>(), qd = x.tail<4>();
      Vector8d dx;
      dx.head<4>() = qd;
      dx.tail<4>() = Accelerations(model, q, qd, u, alpha);
      return dx;
    };
    Vector8d x0 = Vector8d::Zero();
    x0(2) = alpha;
    Eigen::Matrix<double, 8, 8> jac;
    const double h = 1e-6;
    for (int j = 0; j < 8; ++j) {
      Vector8d e = Vector8d::Zero();
      e(j) = h;
      jac.col(j) = (f(x0 + e, 0.0) - f(x0 - e, 0.0)) / (2 * h);
    }
    // Central differences of step 1e-6: truncation ~1e-12, rounding ~1e-10.
    EXPECT_LT((jac - s).norm(), 1e-7 * s.norm()) << ToString(v) << "\n" << jac - s;
    const Vector8d input = (f(x0, 1.0) - f(x0, -1.0)) / 2.0;
    const Vector8d expected = lin.FirstOrderA().inverse() * lin.FirstOrderInput();
    EXPECT_LT((input - expected).norm(), 1e-9 * expected.norm()) << ToString(v);
  }
}

TEST(Simulation, SmallFreeVibrationFromAnEigenvectorOscillatesAtItsEigenvalue) {
  // Verification B of 3.6. Blocked gimbal: every mode oscillates.
  SystemParameters p;
  p.gimbal.stiffness_Nm_per_rad = 7.1442e4;
  for (ModelVariant v : kVariants) {
    const AntennaModel model(p, v);
    const double alpha = M_PI / 2;
    const LinearizedSystem lin = Linearize(model, alpha);
    const ModalAnalysis modes = AnalyzeModes(lin.FirstOrderA(), lin.FirstOrderB());
    for (const Mode& m : modes.modes) {
      const Eigen::VectorXcd phi = modes.right.col(m.index);
      const double eps = 1e-5 / phi.head(4).cwiseAbs().maxCoeff();  // 10 urad peak
      SimulationSetup setup;
      const double period = 2 * M_PI / m.omega_rad_s;
      setup.t_end_s = 3 * period;
      setup.output_points = 61;
      setup.gimbal_rest_rad = alpha;
      for (int i = 0; i < 8; ++i) setup.x0[i] = eps * phi(i).real();
      setup.x0[2] += alpha;
      const SimulationResult r = SimulateNonlinear(model, MotorLaw{}, setup);
      double worst = 0.0;
      for (size_t k = 0; k < r.integration.t.size(); ++k) {
        const std::complex<double> rot = std::exp(m.eigenvalue * r.integration.t[k]);
        for (int i = 0; i < 4; ++i) {
          const double expected = eps * (phi(i) * rot).real() + (i == 2 ? alpha : 0.0);
          worst = std::max(worst, std::abs(r.integration.x[k][i] - expected));
        }
      }
      // Nonlinear terms are O(eps^2) relative: 1e-3 of the 1e-5 rad amplitude.
      EXPECT_LT(worst, 1e-3 * 1e-5) << ToString(v) << " mode at " << m.omega_rad_s << " rad/s";
    }
  }
}

// Fixed-step classical Runge-Kutta on the equations of motion (3.23)
// through the bang-bang maneuver: the reference of the test below, by an
// integrator of its own (no step control, no event location: the switch at
// tau1 falls on a step boundary). Returns q at t = 0 and at every
// `stride`-th step, h = tau1 / steps_per_half.
std::vector<Eigen::Vector4d> RungeKuttaManeuver(const AntennaModel& model, double torque_Nm, double tau1_s,
                                                int steps_per_half, int stride) {
  const double h = tau1_s / steps_per_half;
  Eigen::Vector4d q = Eigen::Vector4d::Zero(), qd = Eigen::Vector4d::Zero();
  std::vector<Eigen::Vector4d> out = {q};
  for (int n = 0; n < 2 * steps_per_half; ++n) {
    const double u = n < steps_per_half ? torque_Nm : -torque_Nm;
    auto acc = [&](const Eigen::Vector4d& qq, const Eigen::Vector4d& vv) { return Accelerations(model, qq, vv, u, 0.0); };
    const Eigen::Vector4d k1q = qd, k1v = acc(q, qd);
    const Eigen::Vector4d k2q = qd + 0.5 * h * k1v, k2v = acc(q + 0.5 * h * k1q, k2q);
    const Eigen::Vector4d k3q = qd + 0.5 * h * k2v, k3v = acc(q + 0.5 * h * k2q, k3q);
    const Eigen::Vector4d k4q = qd + h * k3v, k4v = acc(q + h * k3q, k4q);
    q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    qd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if ((n + 1) % stride == 0) out.push_back(q);
  }
  return out;
}

TEST(Simulation, Theta3FollowsTheRigidPitchAngle) {
  // Verification D of 3.6: Theta3 follows the rigid pitch angle alpha(t) of
  // (3.1), lagging by the flexible system's vibration (up to 2.4 mrad). Both
  // by routes of their own: alpha in closed form, Theta3 - alpha by a fixed-
  // step RK4 re-simulation (200 and 100 steps per output interval,
  // Richardson-extrapolated). The old bound, a lag in [1e-5, 3e-3] rad,
  // passed any simulator within a factor of 100 of the lag.
  for (ModelVariant v : kVariants) {
    const AntennaModel model(SystemParameters{}, v);
    ManeuverJobInput in;
    in.free_time_s = 0.0;
    in.output_points = 301;
    const ManeuverJobResult r = RunManeuverJob(model, in);
    const double m0 = 30.0, accel = m0 / model.RigidAntennaInertia();
    const double tau1 = std::sqrt(2 * (M_PI / 4) / accel);  // (3.47)
    EXPECT_NEAR(r.tau1_s, tau1, 1e-12 * tau1);
    EXPECT_NEAR(r.tau2_s, 2 * tau1, 2e-12 * tau1);
    const std::vector<double>& t = r.simulation.integration.t;
    ASSERT_EQ(t.size(), 301u);
    // The output grid: t_k = k tau2 / 300 = k tau1 / 150.
    const int per_output = 200;
    const std::vector<Eigen::Vector4d> fine = RungeKuttaManeuver(model, m0, tau1, 150 * per_output, per_output);
    const std::vector<Eigen::Vector4d> coarse = RungeKuttaManeuver(model, m0, tau1, 150 * per_output / 2, per_output / 2);
    ASSERT_EQ(fine.size(), t.size());
    double worst = 0.0, reference_worst = 0.0, gap = 0.0, richardson = 0.0;
    for (size_t i = 0; i < t.size(); ++i) {
      ASSERT_NEAR(t[i], i * tau1 / 150, 1e-9) << i;
      const double s = t[i] < tau1 ? t[i] : t[i] - tau1;
      const double alpha = t[i] < tau1 ? 0.5 * accel * s * s : M_PI / 4 + accel * tau1 * s - 0.5 * accel * s * s;
      const double rate = t[i] < tau1 ? accel * s : accel * (tau1 - s);
      // Rounding of alpha ~ 1e-16 x 1.57 rad, of the rate ~ 1e-16 x 0.0215.
      EXPECT_NEAR(r.rigid_pitch[i].angle_rad, alpha, 1e-13) << "t " << t[i];
      EXPECT_NEAR(r.rigid_pitch[i].rate_rad_s, rate, 1e-15) << "t " << t[i];
      // Richardson: (16 q_h - q_2h) / 15 cancels RK4's h^4 error term.
      const double extrapolated = (16 * fine[i](2) - coarse[i](2)) / 15;
      const double lag = r.simulation.integration.x[i][2] - alpha, reference = extrapolated - alpha;
      worst = std::max(worst, std::abs(lag));
      reference_worst = std::max(reference_worst, std::abs(reference));
      gap = std::max(gap, std::abs(lag - reference));
      richardson = std::max(richardson, std::abs(fine[i](2) - coarse[i](2)) / 15.0);
    }
    // The budget: RK4's own error at h = 2.4 ms, |q_h - q_2h| / 15 by
    // Richardson (measured 1.3e-9 rad on report-1992, 1.1e-9 on consistent),
    // is cancelled to its next order by the extrapolation (omega h = 0.024
    // times that at the 9.9 rad/s mode: 3e-11); DOP853 at rtol 1e-11 over the
    // 1450 rad of that mode's phase adds about as much (measured gap 2.8e-11
    // and 2.3e-11 rad). 3e-10 rad is ten times the measured gap and 1.3e-7 of
    // the largest lag (2.36 and 1.85 mrad): a torque wrong by 1e-9 relative
    // (alpha off by 1.6e-9 rad at tau2) fails it.
    EXPECT_LT(richardson, 3e-9) << ToString(v);
    EXPECT_LT(gap, 3e-10) << ToString(v) << " largest lag " << worst;
    EXPECT_NEAR(worst, reference_worst, 3e-10) << ToString(v);
    EXPECT_GT(worst, 1e-3) << ToString(v);  // the flexible system does lag (2.36 and 1.85 mrad)
    EXPECT_NEAR(r.rigid_pitch.back().angle_rad, M_PI / 2, 1e-12);
    EXPECT_NEAR(r.rigid_pitch.back().rate_rad_s, 0.0, 1e-15);
  }
}

TEST(Simulation, BangBangEqualsThreeConstantTorqueRuns) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  const TorqueProfile bang = BangBangProfile(30.0, model.RigidAntennaInertia(), M_PI / 2);
  const double t1 = bang.switch_times_s[1], t2 = bang.switch_times_s[2], t3 = t2 + 20.0;
  SimulationSetup whole;
  whole.t_end_s = t3;
  whole.output_points = 11;
  MotorLaw motor;
  motor.profile = bang;
  const SimulationResult a = SimulateNonlinear(model, motor, whole);
  // The same three pieces run one after the other, each with a constant torque.
  State x{};
  const double pieces[3][3] = {{0.0, t1, 30.0}, {t1, t2, -30.0}, {t2, t3, 0.0}};
  for (const auto& piece : pieces) {
    SimulationSetup s;
    s.t0_s = piece[0];
    s.t_end_s = piece[1];
    s.output_points = 2;
    s.x0 = x;
    MotorLaw constant;
    constant.profile = {{piece[0] - 1.0, piece[1] + 1.0}, {piece[2]}};
    const SimulationResult r = SimulateNonlinear(model, constant, s);
    x = r.integration.x.back();
  }
  for (int i = 0; i < 8; ++i) {
    const double scale = std::abs(x[i]) + 1e-6;
    // Both are integrated to rtol 1e-11; they differ by that error only.
    EXPECT_NEAR(a.integration.x.back()[i], x[i], 1e-7 * scale) << "component " << i;
  }
}

TEST(Simulation, LinearResponseEqualsTheMatrixExponential) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  const LinearizedSystem lin = Linearize(model, M_PI / 2);
  MotorLaw motor;
  motor.feedback = true;
  const Vector8d g = testing_values::ReportGainVector();
  motor.gain_si = GainsToSi(g, model.normalization_kgm2());
  SimulationSetup setup;
  setup.t_end_s = 60.0;
  setup.output_points = 7;
  setup.x0 = ReportTau2Deviation();
  const SimulationResult r = SimulateLinear(lin, motor, setup);
  const Eigen::Matrix<double, 8, 8> a_inv = lin.FirstOrderA().inverse();
  const Eigen::Matrix<double, 8, 8> a_cl =
      a_inv * (lin.FirstOrderB() - lin.FirstOrderInput() * motor.gain_si.transpose());
  Vector8d z0;
  for (int i = 0; i < 8; ++i) z0(i) = setup.x0[i];
  for (size_t k = 0; k < r.integration.t.size(); ++k) {
    const Vector8d z = (a_cl * r.integration.t[k]).exp() * z0;
    for (int i = 0; i < 8; ++i) {
      EXPECT_NEAR(r.integration.x[k][i], z(i), 1e-8 * z0.cwiseAbs().maxCoeff()) << "t " << r.integration.t[k];
    }
  }
}

TEST(Simulation, NonlinearClosedLoopAtConstantPitchMatchesTheLinearDesign) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  const Vector8d g = testing_values::ReportGainVector();
  ResponseJobInput in;
  in.initial_deviation = ReportTau2Deviation();
  in.gains_si = GainsToSi(g, model.normalization_kgm2());
  in.output_points = 241;
  const ResponseJobResult linear = RunResponseJob(model, in);
  in.plant = ResponseJobInput::Plant::kNonlinear;
  const ResponseJobResult nonlinear = RunResponseJob(model, in);
  double worst = 0.0, peak = 0.0;
  for (size_t k = 0; k < linear.dish_angle_rad.size(); ++k) {
    worst = std::max(worst, std::abs(linear.dish_angle_rad[k] - nonlinear.dish_angle_rad[k]));
    peak = std::max(peak, std::abs(linear.dish_angle_rad[k]));
  }
  // Angles of 1e-3 rad: the neglected terms are about 1e-3 relative.
  EXPECT_LT(worst, 1e-2 * peak);
  EXPECT_NEAR(nonlinear.peak_torque_Nm, linear.peak_torque_Nm, 1e-2 * linear.peak_torque_Nm);
}

TEST(Simulation, SaturationClipsTheMotorTorque) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  const Vector8d g = testing_values::ReportGainVector();
  ResponseJobInput in;
  in.initial_deviation = ReportTau2Deviation();
  in.gains_si = GainsToSi(g, model.normalization_kgm2());
  in.saturation_Nm = 10.0;
  const ResponseJobResult r = RunResponseJob(model, in);
  EXPECT_TRUE(r.saturated);
  EXPECT_LE(r.peak_torque_Nm, 10.0);
  in.saturation_Nm = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(RunResponseJob(model, in).saturated);
}

// A controller with states in the motor law (the roll-off designs'
// maneuver checks): a first-order filter of every state at omega_f, then
// the report's gains, u = -k^T x_k. A fast filter (1e4 rad/s) is the
// static feedback to O(1/omega_f); the filter's states rest at 0 until the
// feedback starts at the slew's last switch; a start that is not a switch
// time is refused (the states would switch on inside a step).
TEST(Simulation, AControllerWithStatesIsItsStaticFeedbackWhenFastAndRestsUntilItStarts) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  const Vector8d k = GainsToSi(testing_values::ReportGainVector(), model.normalization_kgm2());
  const auto filter = [&](double omega) {
    ControllerDynamics c;
    c.a = -omega * Eigen::MatrixXd::Identity(8, 8);
    c.b = omega * Eigen::MatrixXd::Identity(8, 8);
    c.c = -k.transpose();
    c.d = Eigen::MatrixXd::Zero(1, 8);
    return c;
  };
  ResponseJobInput in;
  in.initial_deviation = ReportTau2Deviation();
  in.horizon_s = 20.0;
  in.output_points = 201;
  in.gains_si = k;
  const ResponseJobResult fixed = RunResponseJob(model, in);
  in.gains_si.reset();
  in.controller = filter(1e4);
  const ResponseJobResult fast = RunResponseJob(model, in);
  ASSERT_TRUE(fast.completed());
  ASSERT_EQ(fast.simulation.controller_states.size(), fast.simulation.integration.t.size());
  // The filter state lags z by 1/omega_f = 1e-4 s (and starts at 0: u(0) =
  // 0, then the static torque within a few 1e-4 s).
  double worst = 0.0;
  for (size_t i = 1; i < fixed.simulation.torque_Nm.size(); ++i) {
    worst = std::max(worst, std::abs(fixed.simulation.torque_Nm[i] - fast.simulation.torque_Nm[i]));
  }
  EXPECT_EQ(fast.simulation.torque_Nm[0], 0.0);
  EXPECT_LT(worst, 1e-2 * fixed.peak_torque_Nm) << worst;

  // A slew, then the filtered feedback from its last switch.
  MotorLaw motor;
  motor.profile = BangBangProfile(30.0, model.RigidAntennaInertia(), M_PI / 2);
  motor.feedback = true;
  motor.controller = filter(20.0);
  motor.reference_pitch_rad = M_PI / 2;
  motor.feedback_start_s = motor.profile.switch_times_s.back();
  SimulationSetup setup;
  setup.t_end_s = motor.feedback_start_s + 5.0;
  setup.output_points = 101;
  const SimulationResult r = SimulateNonlinear(model, motor, setup);
  ASSERT_TRUE(r.integration.completed());
  bool after = false;
  for (size_t i = 0; i < r.integration.t.size(); ++i) {
    if (r.integration.t[i] < motor.feedback_start_s) {
      EXPECT_EQ(r.controller_states[i].cwiseAbs().maxCoeff(), 0.0) << r.integration.t[i];
    } else if (r.integration.t[i] == motor.feedback_start_s) {
      // The step into the switch evaluates its last stage at the switch
      // time, where the feedback is on (right-continuous, as the profile's
      // torque): measured 4e-13, against 1e-4 rad of the states there.
      EXPECT_LT(r.controller_states[i].cwiseAbs().maxCoeff(), 1e-11);
    } else {
      after = after || r.controller_states[i].cwiseAbs().maxCoeff() > 0.0;
    }
  }
  EXPECT_TRUE(after);
  motor.feedback_start_s += 0.1;  // not a switch time
  EXPECT_THROW(SimulateNonlinear(model, motor, setup), std::invalid_argument);
}

TEST(Simulation, RejectsBadSetups) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kConsistent);
  SimulationSetup s;
  s.t_end_s = 0.0;
  EXPECT_THROW(SimulateNonlinear(model, MotorLaw{}, s), std::invalid_argument);
  s.t_end_s = 1.0;
  s.integrator.relative_tolerance = -1.0;
  EXPECT_THROW(SimulateNonlinear(model, MotorLaw{}, s), std::invalid_argument);
  s.integrator = {};
  MotorLaw m;
  m.profile = {{0.0, 2.0, 1.0}, {1.0, 2.0}};  // out of order
  EXPECT_THROW(SimulateNonlinear(model, m, s), std::invalid_argument);
}

TEST(Simulation, TooFewStepsIsReportedNotHidden) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  SimulationSetup s;
  s.t_end_s = 100.0;
  s.output_points = 2;
  s.x0 = ReportTau2Deviation();
  s.x0[2] += M_PI / 2;
  s.integrator.max_steps = 3;
  const SimulationResult r = SimulateNonlinear(model, MotorLaw{}, s);
  EXPECT_EQ(r.integration.termination, IntegrationTermination::kMaxSteps);
  EXPECT_FALSE(r.integration.message.empty());
}

TEST(TorqueProfile, BangBangTimesAndRigidPitch) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  // I_A = L23^2 M3 + (L23 + Ls1)^2 M4 = 102143.4 kg m^2 (3.5, printed to 0.1).
  EXPECT_NEAR(model.RigidAntennaInertia(), 102143.4, 0.1);
  const TorqueProfile p = BangBangProfile(30.0, model.RigidAntennaInertia(), M_PI / 2);
  // tau1 = sqrt(2 I_A (pi/4) / 30) = 73.13 s (errata; the report prints 73.135).
  EXPECT_NEAR(p.switch_times_s[1], 73.1315, 1e-4);
  EXPECT_NEAR(p.switch_times_s[2], 146.263, 1e-3);
  const RigidPitch half = RigidPitchAt(p, model.RigidAntennaInertia(), p.switch_times_s[1]);
  EXPECT_NEAR(half.angle_rad, M_PI / 4, 1e-12);
  const TorqueProfile coast = BangCoastBangProfile(30.0, 20.0, 100.0);
  const RigidPitch end = RigidPitchAt(coast, 1e5, coast.end_time_s());
  EXPECT_NEAR(end.rate_rad_s, 0.0, 1e-15);
  EXPECT_EQ(coast.TorqueAt(50.0), 0.0);
  EXPECT_EQ(coast.TorqueAt(110.0), -30.0);
}

TEST(RigidBodyLoads, StaticTheta4IsTheMeanOfTheDynamicOne) {
  // Verification A of 3.6: the dynamic Theta4 oscillates about the static one.
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  ManeuverJobInput in;
  in.free_time_s = 0.0;
  in.output_points = 2001;
  const ManeuverJobResult r = RunManeuverJob(model, in);
  double dynamic = 0.0, static_value = 0.0;
  int n = 0;
  for (size_t i = 0; i < r.simulation.integration.t.size(); ++i) {
    if (r.simulation.integration.t[i] >= r.tau1_s) break;
    dynamic += r.simulation.integration.x[i][3];
    static_value += r.loads[i].theta4_static_rad;
    ++n;
  }
  // (3.61): M0 (Ls1 + L23) M4 Ls1 / (I_A lambda4) = 283.7 urad (the report
  // prints 179.4 urad, a slip: design/errata.md).
  EXPECT_NEAR(static_value / n, -283.7e-6, 0.1e-6);
  // Averaging over about 12 periods of the 9.9 rad/s mode: 1 % agreement.
  EXPECT_NEAR(dynamic / n, static_value / n, 1e-2 * std::abs(static_value / n));
}

TEST(SettlingTime, LastEntryIntoTheBand) {
  const std::vector<double> t = {0, 1, 2, 3, 4};
  EXPECT_EQ(SettlingTime(t, {1.0, -0.5, 0.02, 0.005, 0.001}, 0.01), 3.0);
  EXPECT_EQ(SettlingTime(t, {1.0, -0.5, 0.02, 0.005, 0.02}, 0.01), -1.0);
}

}  // namespace
}  // namespace antenna
