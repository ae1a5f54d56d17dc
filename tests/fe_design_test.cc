// The design engine on the FE mast (design/formulation.h with SystemMember:
// a plant of any size): the collocated controller optimised on the FE
// modal model with structural damping, from the FE slew's own end state,
// through the sensors' angle and rate outputs, and checked by an
// independent route: the realised controller closed around the FE system
// as StateSpaceSystems (Feedback), its eigenvalues, and its torque by the
// matrix exponential on a dense grid.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include "design/controller.h"
#include "design/formulation.h"
#include "design/formulation_registry.h"
#include "design/solve_gain_problem.h"
#include "formulation_check.h"
#include "fe/beam.h"
#include "fe/fe_analysis.h"
#include "fe/fe_maneuver.h"
#include "fe/fe_system.h"
#include "fe/sparse_modes.h"
#include "linear/state_space.h"
#include "robust/loop_margins.h"
#include "model/antenna_model.h"
#include "sim/torque_profile.h"

namespace antenna {
namespace {

struct FeCase {
  StateSpaceSystem plant;
  Eigen::VectorXd x0;
  double normalization_kgm2 = 0.0;
};

// 20 elements, 12 modes with 0.5 % damping, the sensors of appendix C; the
// state after the FE slew (30 Nm bang-bang, 8 beam modes), on the modes as
// the fe_modes job projects it: eta = Phi^T M q.
FeCase MakeFeCase(int num_modes = 12) {
  const SystemParameters p;
  BeamMesh mesh;
  mesh.elements = 20;
  const FeSystem s = AssembleFeSystem(p, mesh, std::numbers::pi / 2);
  SparseModesOptions options;
  options.modes = num_modes;
  const SparseModes modes = LowestModes(s.stiffness, s.mass, options);
  EXPECT_TRUE(modes.success());
  const AntennaModel model(p, ModelVariant::kConsistent);
  MastSensorGeometry g;
  g.link1_length_m = model.link1_length_m();
  g.link2_length_m = model.link2_length_m();
  g.crossover_m = 0.9029 * (model.link1_length_m() + model.link2_length_m());
  FeModalModel m = ReduceToModes(s, modes.eigenvalues, modes.vectors, FeSensorMatrix(s, g));
  AddModalDamping(0.005, &m);
  FeManeuverOptions mo;
  mo.beam_modes = 8;
  const FeManeuverResult slew = SimulateFeManeuver(
      p, s.mesh, BangBangProfile(30.0, model.RigidAntennaInertia(), std::numbers::pi / 2), std::numbers::pi / 2, mo);
  EXPECT_TRUE(slew.completed()) << slew.message;
  FeCase c;
  c.plant = FeModalSystem(m);
  c.x0.resize(2 * num_modes);
  c.x0 << modes.vectors.transpose() * (s.mass * slew.q), modes.vectors.transpose() * (s.mass * slew.qd);
  c.normalization_kgm2 = model.normalization_kgm2();
  return c;
}

// The collocated design of problems/consistent/max-decay-collocated-30Nm.yaml
// (designed on the 4-DOF model), report units.
Vector8d CollocatedStart() {
  Vector8d g = Vector8d::Zero();
  g(2) = 6.567059194034644e-05;
  g(6) = 0.002994966770596132;
  return g;
}

// Measured: without a roll-off 0.02884 1/s at the 30 Nm limit (the 4-DOF
// design, 0.03126 1/s on this loop, needs more than 30 Nm from the FE
// slew's state); through a 20 rad/s roll-off 0.05019 1/s at 27.86 Nm, a
// decay KKT point. The roll-off's states start at 0 when the loop closes
// (the formulation's convention, MemberLoop): u(0) = 0, a soft start. That,
// not the filtering of the higher modes, is what lets the gains double: the
// same gains with the filter state at y(0) (a filter that ran through the
// slew) peak at 64.4 Nm. On 30 modes the slowest decays are 0.02884 and
// 0.05019. Margins below.
TEST(FeDesign, CollocatedMaxDecayOnTheFeMastHoldsOnTheRealisedLoop) {
  const FeCase fe = MakeFeCase();
  const FeCase fine = MakeFeCase(30);
  std::vector<double> decays;
  for (double corner : {0.0, 20.0}) {
    FormulationOptions o;
    o.objective = "max_decay";
    o.controller.structure = "measured_states";
    o.controller.measured_states = {"th3_minus_alpha_rad", "th3_rate_rad_s"};
    o.controller.measurement_filter_rad_s = corner;
    o.max_torque_Nm = 30.0;
    const GainFormulation f({SystemMember{fe.plant, fe.x0}}, fe.normalization_kgm2, o, CollocatedStart());
    const int nk = corner > 0.0 ? 2 : 0;
    ASSERT_EQ(f.loop(0).loop.num_states(), 24 + nk);
    const OptimizationResult r = SolveGainProblem(f, SolverOptions{});
    const double decay = r.x.back();
    // The 4-DOF design's own decay on the FE loop: the start's s.
    EXPECT_TRUE(r.kkt.satisfied) << corner << " " << r.termination;
    const Eigen::VectorXd p = f.Parameters(r.x.data());

    const StateSpaceSystem k = f.structure().Realize(p);
    const StateSpaceSystem cl = Feedback(fe.plant, k);
    ASSERT_EQ(cl.num_states(), 24 + nk);
    const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(cl.a).eigenvalues();
    const double slowest = (-lambda.real()).minCoeff();
    EXPECT_GE(slowest, decay - 1e-6) << corner;
    // The torque u = C_k x_k + D_k y from (x0, 0), every 2 ms over 120 s.
    Eigen::VectorXd x = Eigen::VectorXd::Zero(24 + nk);
    x.head(24) = fe.x0;
    const int angle = fe.plant.OutputIndex("th3_minus_alpha_rad"), rate = fe.plant.OutputIndex("th3_rate_rad_s");
    const Eigen::MatrixXd step = (cl.a * 0.002).exp();
    double peak = 0.0;
    for (int i = 0; i <= 60000; ++i) {
      const double ya = fe.plant.c.row(angle).dot(x.head(24)), yr = fe.plant.c.row(rate).dot(x.head(24));
      double u = k.d(0, 0) * ya + k.d(0, 1) * yr;
      if (nk > 0) u += (k.c * x.tail(nk))(0);
      peak = std::max(peak, std::abs(u));
      x = step * x;
    }
    EXPECT_LE(peak, 30.0 * (1.0 + 1e-4)) << corner;
    if (nk > 0) {  // the filter state at y(0) instead of 0: the soft start gone
      Eigen::VectorXd y0 = x;
      y0.setZero();
      y0.head(24) = fe.x0;
      y0(24) = fe.plant.c.row(angle).dot(fe.x0);
      y0(25) = fe.plant.c.row(rate).dot(fe.x0);
      double tracked = 0.0;
      for (int i = 0; i <= 60000; ++i) {
        tracked = std::max(tracked, std::abs((k.c * y0.tail(nk))(0)));
        y0 = step * y0;
      }
      EXPECT_GT(tracked, 2.0 * 30.0) << "measured 64.4 Nm";
    }
    // The design on 12 modes holds on 30: the slowest mode is a low one.
    const Eigen::VectorXcd l30 = Eigen::EigenSolver<Eigen::MatrixXd>(Feedback(fine.plant, k).a).eigenvalues();
    EXPECT_NEAR((-l30.real()).minCoeff(), slowest, 1e-3 * slowest) << corner;
    // Its margins at the motor on the FE loop, through the sensors
    // (robust/loop_margins.h). Measured: disk gain margin 15.3 dB, disk
    // phase margin 70 deg, delay margin 54 ms without the roll-off; 7.9 dB,
    // 46 deg, 25 ms through it (its lag). Both keep the 6 dB disk margin an
    // engineer would ask of a flight loop.
    const LoopMargins lm = ComputeLoopMargins(fe.plant, k);
    EXPECT_TRUE(lm.closed_loop_stable) << corner;
    EXPECT_GE(20.0 * std::log10(lm.disk_gain_margin), 6.0) << corner;
    decays.push_back(decay);
  }
  ASSERT_EQ(decays.size(), 2u);
  EXPECT_GT(decays[1], 1.5 * decays[0]);
}

// The formulation's derivatives on an FE SystemMember (6 modes, 14 states
// with the roll-off, every objective) against central differences, and a
// set of plants of two sizes refused (its rows would not line up).
TEST(FeDesign, SystemMemberJacobiansEqualCentralDifferencesAndSizesMustAgree) {
  const FeCase fe = MakeFeCase(6);
  for (const std::string& objective : {"min_norm", "max_decay", "min_peak_torque", "max_damping", "max_smoothed_decay"}) {
    FormulationOptions o;
    o.objective = objective;
    o.controller.structure = "measured_states";
    o.controller.measured_states = {"th3_minus_alpha_rad", "th3_rate_rad_s"};
    o.controller.measurement_filter_rad_s = 20.0;
    o.samples = 41;
    o.horizon_s = 20.0;
    const GainFormulation f({SystemMember{fe.plant, fe.x0}}, fe.normalization_kgm2, o, CollocatedStart());
    std::vector<double> x = f.StartingPoint();
    if (objective == "max_damping") {
      // Its s at the start is where the damping rows are just met: none
      // above 0, on all 7 of them (6 or more oscillatory modes; its tight s
      // once counted 4).
      std::vector<double> c(f.num_constraints());
      FormulationWorkspace w;
      f.Constraints(x.data(), c.data(), nullptr, &w);
      const int first = ConstraintBlockNamed("decay").Rows(o, 14);
      const int rows = ConstraintBlockNamed("damping").Rows(o, 14);
      ASSERT_EQ(rows, 7);
      EXPECT_LE(*std::max_element(c.begin() + first, c.begin() + first + rows), 1e-12);
      EXPECT_GE(*std::max_element(c.begin() + first, c.begin() + first + rows), -1e-12);
    }
    for (double& v : x) v *= 1.01;
    // The eigenvalues of an FE loop carry rounding of about 16 eps |A| with
    // |A| ~ omega_max^2 (measured on 12 modes: 2.8e-10 at 166 rad/s, the
    // difference quotient's error falling as 1/h from 1e-6 to 1e-2 of p);
    // on 6 modes (58 rad/s) a step of 1e-5 and the rows' rounding at 1e-11
    // relative (formulation_check.h).
    ExpectDerivativesMatchCentralDifferences(f, x, objective, 1e-5, 1e-11);
  }
  FormulationOptions o;
  o.objective = "max_decay";
  o.controller.structure = "measured_states";
  o.controller.measured_states = {"th3_minus_alpha_rad", "th3_rate_rad_s"};
  const FeCase other = MakeFeCase(8);  // 16 states against 12
  EXPECT_THROW(GainFormulation({SystemMember{fe.plant, fe.x0}, SystemMember{other.plant, other.x0}},
                               fe.normalization_kgm2, o, CollocatedStart()),
               std::invalid_argument);
}

}  // namespace
}  // namespace antenna
