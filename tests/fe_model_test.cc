// The finite-element mast: element matrices, the sparse eigen-solution, the
// cantilever of section 2.2, the system's assembly and the sensors of
// appendix C, each against an independent route.

#include <cmath>
#include <numbers>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "fe/beam.h"
#include "fe/fe_analysis.h"
#include "fe/fe_system.h"
#include "fe/sparse_modes.h"
#include "model/antenna_model.h"
#include "model/cantilever.h"

namespace antenna {
namespace {

// The textbook element (Przemieniecki; Cook et al. eq. 16.3-5): the
// quadrature of the energies must give exactly these.
TEST(FeBeam, ElementMatricesEqualTheClosedForm) {
  const double h = 1.7, ei = 3.2e6, m = 15.9;
  const BeamElementMatrices e = HermiteBeamElement(h, ei, m);
  Eigen::Matrix4d k, mm;
  k << 12, 6 * h, -12, 6 * h, 6 * h, 4 * h * h, -6 * h, 2 * h * h, -12, -6 * h, 12, -6 * h, 6 * h, 2 * h * h,
      -6 * h, 4 * h * h;
  k *= ei / (h * h * h);
  mm << 156, 22 * h, 54, -13 * h, 22 * h, 4 * h * h, 13 * h, -3 * h * h, 54, 13 * h, 156, -22 * h, -13 * h,
      -3 * h * h, -22 * h, 4 * h * h;
  mm *= m * h / 420.0;
  // Rounding of the 4-point quadrature: a few ulps of the largest entry.
  EXPECT_LT((e.stiffness - k).cwiseAbs().maxCoeff(), 1e-12 * k.cwiseAbs().maxCoeff());
  EXPECT_LT((e.mass - mm).cwiseAbs().maxCoeff(), 1e-12 * mm.cwiseAbs().maxCoeff());
}

CantileverBeam Mast(double m, TipLoad tip = {}) { return CantileverBeam{60.693, 32.39e6, m, tip}; }

TEST(FeBeam, BareCantileverFrequenciesMatchTheAnalyticRoots) {
  const CantileverBeam beam = Mast(15.931);
  const std::vector<double> exact = NaturalFrequencies(beam, 4);
  const FeCantileverModes fe = SolveFeCantilever(beam, 64, 4);
  for (int i = 0; i < 4; ++i) {
    // The FE frequency is an upper bound (Rayleigh-Ritz with a consistent
    // mass); with 64 elements the h^4 error of mode 4 is 6.0e-7 (mode 3:
    // 1.6e-7, measured), so 1e-6 fails on any error of the element.
    EXPECT_GT(fe.omega_rad_s[i], exact[i] * (1.0 - 1e-12)) << i;
    EXPECT_NEAR(fe.omega_rad_s[i] / exact[i], 1.0, 1e-6) << i;
  }
}

TEST(FeBeam, ConvergesAtTheRateOfTheCubicElement) {
  const CantileverBeam beam = Mast(14.238, {274.585, 2725.96});
  const double exact = NaturalFrequencies(beam, 2)[1];
  double previous = 0.0;
  for (int n = 4; n <= 32; n *= 2) {
    const double error = SolveFeCantilever(beam, n, 2).omega_rad_s[1] / exact - 1.0;
    ASSERT_GT(error, 0.0);
    if (previous > 0.0) {
      const double rate = std::log2(previous / error);
      // Eigenvalue error of cubic Hermite elements ~ h^(2(p+1-m)) = h^4.
      EXPECT_NEAR(rate, 4.0, 0.25) << n;
    }
    previous = error;
  }
}

TEST(FeBeam, SparseModesEqualTheDenseGeneralizedEigenproblem) {
  const BeamMatrices b = AssembleCantilever(Mast(15.931, {274.585, 2725.96}), 12);
  SparseModesOptions options;
  options.modes = 6;
  const SparseModes sparse = LowestModes(b.stiffness, b.mass, options);
  ASSERT_TRUE(sparse.success());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(Eigen::MatrixXd(b.stiffness),
                                                                   Eigen::MatrixXd(b.mass));
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(sparse.eigenvalues(i) / dense.eigenvalues()(i), 1.0, 1e-10) << i;
  // M-orthonormal vectors.
  const Eigen::MatrixXd g = sparse.vectors.transpose() * (b.mass * sparse.vectors);
  EXPECT_LT((g - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT(sparse.max_relative_residual, 1e-10);
}

TEST(FeBeam, CrossoverPointMatchesTheAnalyticShape) {
  const CantileverBeam beam = Mast(14.238, {274.585, 2725.96});
  const double omega2 = NaturalFrequencies(beam, 2)[1];
  const FeCantileverModes fe = SolveFeCantilever(beam, 100, 2);
  EXPECT_NEAR(fe.crossover_x_over_L, CrossoverPoint(beam, omega2), 1e-6);
  // And the bare beam's 0.783 L of section 2.2.
  const CantileverBeam bare = Mast(14.238);
  EXPECT_NEAR(SolveFeCantilever(bare, 100, 2).crossover_x_over_L, 0.783, 5e-4);
}

TEST(FeSystem, TopBodiesAreTheFourDofModelsBodies) {
  // The consistent 4-DOF mass matrix is its links plus the top bodies seen
  // through w_top = L1 th1 + L2 th2, w'_top = th2.
  const SystemParameters p;
  const AntennaModel model(p, ModelVariant::kConsistent);
  const ModelGeometry<double> g{model.link1_length_m(), model.link2_length_m(), p.mast.tip_offset_m,
                                p.antenna.boom_length_m, p.antenna.dish_arm_length_m};
  for (double alpha : {0.0, 0.7, std::numbers::pi / 2}) {
    const Eigen::Vector4d q(0.0, 0.0, alpha, 0.0);
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    t.row(0) << g.link1_length_m, g.link2_length_m, 0.0, 0.0;
    t.row(1) << 0.0, 1.0, 0.0, 0.0;
    const Eigen::Matrix4d links = MastMassMatrix(g, p.mast.mass_per_length_kg_per_m, 0.0);
    const Eigen::Matrix4d via_top = links + t.transpose() * TopBodiesMass(p, alpha) * t;
    const Eigen::Matrix4d direct = model.MassMatrix<double>(q);
    EXPECT_LT((via_top - direct).cwiseAbs().maxCoeff(), 1e-9 * direct.cwiseAbs().maxCoeff()) << alpha;
  }
}

TEST(FeSystem, SensorsGiveBackTheFourDofAngles) {
  // Appendix C on the 4-DOF kinematics: x_top = L1 th1 + L2 th2 and
  // x_kL = L1 th1 + (kL - L1) th2.
  const MastSensorGeometry g{46.37, 14.32, 0.9029 * 60.693};
  const double th1 = 2.1e-4, th2 = -3.3e-4;
  const Eigen::Vector2d back = MastAnglesFromDisplacements(
      g, g.link1_length_m * th1 + g.link2_length_m * th2,
      g.link1_length_m * th1 + (g.crossover_m - g.link1_length_m) * th2);
  EXPECT_NEAR(back(0), th1, 1e-15);
  EXPECT_NEAR(back(1), th2, 1e-15);
}

TEST(FeSystem, SensorMatrixOnExactlyRepresentedFields) {
  SystemParameters p;
  BeamMesh mesh;
  mesh.elements = 7;  // kL falls inside an element
  const FeSystem s = AssembleFeSystem(p, mesh, std::numbers::pi / 2);
  const MastSensorGeometry g{46.37, 60.693 - 46.37, 0.9029 * 60.693};
  const Eigen::MatrixXd c = FeSensorMatrix(s, g);
  // w = a x^2 + b x is in the cubic Hermite space: the sensors read
  // w(L), w(kL) exactly, and the transform gives the angles.
  const double a = 1e-6, b = 2e-5, h = mesh.element_length_m();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(s.size());
  for (int i = 1; i <= mesh.elements; ++i) {
    const double x = i * h;
    q(DeflectionIndex(i)) = a * x * x + b * x;
    q(SlopeIndex(i)) = 2 * a * x + b;
  }
  q(s.gimbal()) = 0.01;
  q(s.dish()) = -0.02;
  const Eigen::Vector4d theta = c * q;
  const double l = mesh.length_m, kl = g.crossover_m;
  const Eigen::Vector2d expect = MastAnglesFromDisplacements(g, a * l * l + b * l, a * kl * kl + b * kl);
  EXPECT_NEAR(theta(0), expect(0), 1e-15);
  EXPECT_NEAR(theta(1), expect(1), 1e-15);
  EXPECT_EQ(theta(2), 0.01);
  EXPECT_EQ(theta(3), -0.02);
}

TEST(FeSystem, FreeGimbalHasARigidBodyModeAtZero) {
  SystemParameters p;  // case 1: no gimbal spring
  BeamMesh mesh;
  mesh.elements = 20;
  const FeSystem s = AssembleFeSystem(p, mesh, std::numbers::pi / 2);
  SparseModesOptions options;
  options.modes = 6;
  const SparseModes modes = LowestModes(s.stiffness, s.mass, options);
  ASSERT_TRUE(modes.success());
  EXPECT_LT(std::abs(modes.eigenvalues(0)), 1e-8);
  EXPECT_GT(modes.eigenvalues(1), 0.01);
  // A shift on that eigenvalue is refused.
  options.shift_rad2_per_s2 = 0.0;
  EXPECT_EQ(LowestModes(s.stiffness, s.mass, options).termination, SparseModesTermination::kShiftSingular);
}

}  // namespace
}  // namespace antenna

namespace antenna {
namespace {

// The modal reduction on all N modes is a change of coordinates: the closed
// loop on it has the eigenvalues of the full-order closed loop
//   [[0, I], [-M^-1 (K + b k_d^T S), -M^-1 (C + b k_v^T S)]].
TEST(FeSystem, FullModalBasisClosedLoopEqualsTheFullOrderClosedLoop) {
  SystemParameters p;
  p.gimbal.damping_Nms_per_rad = 500.0;  // case 3: a damper enters C
  BeamMesh mesh;
  mesh.elements = 8;
  const FeSystem s = AssembleFeSystem(p, mesh, 1.2);
  const MastSensorGeometry g{46.37, 60.693 - 46.37, 0.9029 * 60.693};
  const Eigen::MatrixXd sensors = FeSensorMatrix(s, g);
  const Eigen::MatrixXd m(s.mass), k(s.stiffness), c(s.damping);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(k, m);
  const FeModalModel modal = ReduceToModes(s, dense.eigenvalues(), dense.eigenvectors(), sensors);
  Vector8d gains;
  gains << -3e4, 1e4, 7e3, -1e3, -2e5, 7e4, 1e4, 5e3;  // SI, the size of the report's design
  const Eigen::VectorXcd reduced = EigenvaluesByModulus(ModalStateMatrix(modal, &gains));

  const int n = s.size();
  const Eigen::MatrixXd minv = m.inverse();
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  full.topRightCorner(n, n).setIdentity();
  full.bottomLeftCorner(n, n) = -minv * (k + s.input * (gains.head<4>().transpose() * sensors));
  full.bottomRightCorner(n, n) = -minv * (c + s.input * (gains.tail<4>().transpose() * sensors));
  const Eigen::VectorXcd direct = EigenvaluesByModulus(full);
  ASSERT_EQ(reduced.size(), direct.size());
  // The eight lowest: what the spillover analysis reports. Both are QR
  // eigenvalues of 36x36 matrices whose entries span 1e0..1e9: 1e-7 1/s.
  for (int i = 0; i < 8; ++i) EXPECT_LT(std::abs(reduced(i) - direct(i)), 1e-7) << i;
}

}  // namespace
}  // namespace antenna

#include <unsupported/Eigen/MatrixFunctions>

#include "fe/fe_maneuver.h"
#include "sim/torque_profile.h"

namespace antenna {
namespace {

// The bang-bang 0 -> 90 deg slew of the consistent model's rigid inertia at
// 30 Nm on a 20-element mast with 4 beam modes (the maneuver tests' slew).
FeManeuverResult FeBangBangSlew(FeManeuverOptions options) {
  const SystemParameters p;
  BeamMesh mesh;
  mesh.elements = 20;
  const AntennaModel model(p, ModelVariant::kConsistent);
  const TorqueProfile profile = BangBangProfile(30.0, model.RigidAntennaInertia(), std::numbers::pi / 2);
  options.beam_modes = 4;
  return SimulateFeManeuver(p, mesh, profile, std::numbers::pi / 2, options);
}

TEST(FeManeuver, MotorWorkEqualsTheEnergyAndTheSlewEndsNearThePitch) {
  // Energy balance T + V = W_motor at every switch: the velocity terms from
  // the Jets of AntennaMassMatrix are right only if this holds (a wrong
  // Coriolis term pumps energy). The bang-bang ends the rigid antenna at
  // 90 deg; the flexible mast leaves the gimbal within 1e-4 rad of it.
  const FeManeuverResult r = FeBangBangSlew({});
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_LT(r.energy_balance_error, 1e-9);
  EXPECT_NEAR(r.gimbal_angle_rad, std::numbers::pi / 2, 1e-4);
  EXPECT_GT(std::abs(r.top_slope_rad), 1e-6);  // the mast does move
}

// The mast's structural damping in the slew: the dampers take W - (T + V)
// from the motor's work, none without damping, and for light damping in
// proportion to zeta (the dissipation 2 zeta omega_i xi_i'^2 along a motion
// that light damping hardly changes: over the 150 s slew the lowest mode,
// 0.9 rad/s, decays by exp(-zeta omega t) = 1 - 1.4e-3 at zeta = 1e-5, so 2
// zeta takes twice what zeta takes to 1e-2; at zeta = 1e-3 the decay,
// 13 %, makes it 1.64 times); a damping on the wrong sign or variable gives
// a negative or no deficit.
TEST(FeManeuver, StructuralDampingTakesEnergyInProportionToZeta) {
  FeManeuverOptions options;
  const auto deficit = [&](double zeta) {
    options.structural_damping_ratio = zeta;
    const FeManeuverResult r = FeBangBangSlew(options);
    EXPECT_TRUE(r.completed()) << r.message;
    return (r.motor_work_J - r.final_energy_J) / r.motor_work_J;
  };
  const double none = deficit(0.0), light = deficit(1e-5), twice = deficit(2e-5);
  EXPECT_LT(std::abs(none), 1e-9);
  EXPECT_GT(light, 1e-6);
  EXPECT_NEAR(twice / light, 2.0, 1e-2);
  options.structural_damping_ratio = 1.0;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "structural_damping_ratio: must be in [0, 1)");
}

// The FE slew runs on the 4-DOF maneuver's integrator: its time limit is a
// typed ending (the state where it stopped), not an exception.
TEST(FeManeuver, TheTimeLimitIsATypedEnding) {
  RunControl control;
  control.set_time_limit_s(1e-9);
  FeManeuverOptions options;
  options.integrator.control = &control;
  const FeManeuverResult r = FeBangBangSlew(options);
  EXPECT_EQ(r.termination, IntegrationTermination::kTimeLimit);
  EXPECT_FALSE(r.completed());
  options.integrator.control = nullptr;
  options.integrator.max_steps = 5;  // steps between two switches
  EXPECT_EQ(FeBangBangSlew(options).termination, IntegrationTermination::kMaxSteps);
}

TEST(FeManeuver, UnclippedResponseEqualsTheMatrixExponential) {
  SystemParameters p;
  BeamMesh mesh;
  mesh.elements = 20;
  const FeSystem s = AssembleFeSystem(p, mesh, std::numbers::pi / 2);
  SparseModesOptions options;
  options.modes = 8;
  const SparseModes modes = LowestModes(s.stiffness, s.mass, options);
  ASSERT_TRUE(modes.success());
  const MastSensorGeometry g{46.37, 60.693 - 46.37, 0.9029 * 60.693};
  FeModalModel m = ReduceToModes(s, modes.eigenvalues, modes.vectors, FeSensorMatrix(s, g));
  AddModalDamping(0.01, &m);
  // Collocated PD on the gimbal plus a little mast-rate feedback: a stable
  // loop, so that the test compares two accurate solutions, not two blow-ups.
  Vector8d gains;
  gains << 0.0, 0.0, 2e3, 0.0, -500.0, 0.0, 2e4, 0.0;
  Eigen::VectorXd eta0 = Eigen::VectorXd::Zero(8), rate0 = Eigen::VectorXd::Zero(8);
  eta0(1) = 1e-3;
  rate0(2) = -2e-4;
  const Eigen::VectorXd dish = Eigen::VectorXd::Ones(8);
  const double horizon = 10.0;
  const FeClippedResponse r = SimulateFeClippedResponse(m, dish, gains, eta0, rate0, 1e9, horizon, 11);
  ASSERT_TRUE(r.completed()) << r.message;
  const Eigen::MatrixXd a = ModalStateMatrix(m, &gains);
  Eigen::VectorXd x0(16);
  x0 << eta0, rate0;
  const Eigen::VectorXd x = (a * horizon).exp() * x0;
  // DOP853 at rtol 1e-10 against Pade: agreement to 1e-7 of the state's size.
  EXPECT_NEAR(r.dish_angle_rad.back(), dish.dot(x.head(8)), 1e-7 * x0.norm());
  EXPECT_FALSE(r.saturated);
}

}  // namespace
}  // namespace antenna
