// Controller structures in the design engine (design/controller_registry.h,
// design/formulation.h): the measured-states structure's map g = C_y^T p,
// its closed loop by two routes, the formulation's chained Jacobians
// against central differences and against the state feedback's own
// columns, and a design that leaves the unmeasured gains at 0.

#include <gtest/gtest.h>

#include <cmath>

#include "design/controller_registry.h"
#include "design/formulation.h"
#include "design/formulation_registry.h"
#include "jobs/design_job.h"
#include "linear/linearization.h"
#include "model/antenna_model.h"
#include "formulation_check.h"
#include "report_values.h"

namespace antenna {
namespace {

DesignPlant Plant() {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  return {Linearize(model, M_PI / 2), model.normalization_kgm2()};
}
Vector8d Tau2() { return Vector8d(testing_values::ReportTau2Deviation().data()); }

// The instruments of appendix C and the gimbal: th1, th2 (accelerometers),
// th3 - alpha (gimbal encoder) and their rates; the dish bending th4 not.
ControllerOptions WithoutDishBending() {
  ControllerOptions c;
  c.structure = "measured_states";
  c.measured_states = {"th1_rad", "th2_rad", "th3_minus_alpha_rad", "th1_rate_rad_s", "th2_rate_rad_s",
                       "th3_rate_rad_s"};
  return c;
}

TEST(ControllerStructure, MeasuredStatesMapTheirGainsAndZeroTheOthers) {
  ControllerOptions c;
  c.structure = "measured_states";
  c.measured_states = {"th4_rate_rad_s", "th1_rad"};  // any order
  const GainStructure s = MakeControllerStructure(c, 2.0);
  ASSERT_EQ(s.num_parameters(), 2);
  EXPECT_EQ(s.parameter_names(), (std::vector<std::string>{"g8", "g1"}));
  Vector8d g;
  g << 1, 2, 3, 4, 5, 6, 7, 8;
  const Eigen::VectorXd p = s.Parameters(g);
  EXPECT_EQ(p(0), 8.0);
  EXPECT_EQ(p(1), 1.0);
  Vector8d expected = Vector8d::Zero();
  expected(0) = 1.0;
  expected(7) = 8.0;
  EXPECT_EQ(s.Project(g), expected);
  const StateSpaceSystem k = s.Realize(p);
  EXPECT_EQ(k.inputs, c.measured_states);
  EXPECT_EQ(k.d(0, 0), -16.0);  // u = -m L^3 p^T y
  EXPECT_EQ(k.d(0, 1), -2.0);
  // The state feedback: p = g exactly.
  const GainStructure full = MakeControllerStructure(ControllerOptions{}, 2.0);
  EXPECT_EQ(full.Project(g), g);
  std::string error;
  c.measured_states = {"th1_rad", "th1_rad"};
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_EQ(error, "measured_states: th1_rad is listed twice");
  c.measured_states = {};
  EXPECT_FALSE(c.IsValid(&error));
  c.structure = "state_feedback";
  c.measured_states = {"th1_rad"};
  EXPECT_FALSE(c.IsValid(&error));
  c.structure = "observer";
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_NE(error.find("state_feedback, measured_states"), std::string::npos) << error;
}

// The closed loop of the realised controller (its inputs a subset of the
// states, ClosedLoopStateMatrix's S) equals the design plant's A^-1 B(g) of
// the projected gains (closed_loop.h, from g directly).
TEST(ControllerStructure, ClosedLoopOfMeasuredStatesEqualsThePlantsOfTheProjectedGains) {
  const DesignPlant plant = Plant();
  const GainStructure s = MakeControllerStructure(WithoutDishBending(), plant.normalization_kgm2);
  const Vector8d g = s.Project(testing_values::ReportGainVector());
  EXPECT_EQ(g(3), 0.0);
  EXPECT_EQ(g(7), 0.0);
  const Eigen::MatrixXd via_controller = ClosedLoopStateMatrix(plant, s.Realize(s.Parameters(g)));
  const Matrix8d direct = plant.ClosedLoopMatrix(g);
  // Two LU solves of one system whose right-hand sides differ in rounding.
  EXPECT_LE((via_controller - direct).cwiseAbs().maxCoeff(), 1e-12 * direct.cwiseAbs().maxCoeff());
}

// The formulation on 6 parameters: its rows at x equal the state-feedback
// formulation's at the same gains, and each Jacobian column is that
// formulation's column of the same gain, rescaled (d/dx_i = d/dg_(s_i) c_i):
// the chain by a second route. And the columns equal central differences.
TEST(ControllerStructure, FormulationOnMeasuredStatesChainsTheGainJacobian) {
  const DesignPlant plant = Plant();
  const std::vector<int> measured = {0, 1, 2, 4, 5, 6};
  for (const std::string& objective : ObjectiveNames()) {
    FormulationOptions o;
    o.objective = objective;
    o.samples = 41;
    o.horizon_s = 20.0;
    o.initial_deviation = Tau2();
    const GainFormulation full(plant, o, testing_values::ReportGainVector());
    o.controller = WithoutDishBending();
    const GainFormulation part(plant, o, testing_values::ReportGainVector());
    ASSERT_EQ(part.num_parameters(), 6);
    ASSERT_EQ(part.num_variables(), full.num_variables() - 2) << objective;
    ASSERT_EQ(part.num_constraints(), full.num_constraints());
    std::vector<double> x = part.StartingPoint();
    for (double& v : x) v *= 1.01;
    const Vector8d g = part.Gains(x.data());
    EXPECT_EQ(g(3), 0.0);
    EXPECT_EQ(g(7), 0.0);
    // The same gains (and s) in the full formulation's variables.
    std::vector<double> xf = full.StartingPoint();
    const std::vector<double> xf0 = xf;
    const Vector8d gf0 = full.Gains(xf0.data());
    for (int i = 0; i < 8; ++i) xf[i] = g(i) == 0.0 ? 0.0 : xf0[i] * g(i) / gf0(i);
    if (full.has_slack()) xf[8] = x[6];
    ASSERT_LE((full.Gains(xf.data()) - g).cwiseAbs().maxCoeff(), 1e-14 * g.cwiseAbs().maxCoeff());
    const int m = part.num_constraints(), n = part.num_variables(), nf = full.num_variables();
    std::vector<double> c(m), jac(static_cast<size_t>(m) * n), cf(m), jacf(static_cast<size_t>(m) * nf);
    FormulationWorkspace w, wf;
    part.Constraints(x.data(), c.data(), jac.data(), &w);
    full.Constraints(xf.data(), cf.data(), jacf.data(), &wf);
    // dg_q/dx_i of each formulation: its scale c_i.
    const auto scale = [](const GainFormulation& f, int i) {
      std::vector<double> e(f.num_variables(), 0.0);
      e[i] = 1.0;
      return f.Gains(e.data()).cwiseAbs().maxCoeff();
    };
    for (int r = 0; r < m; ++r) {
      // Equal gains up to the last bit of the rescaling: rows to rounding.
      EXPECT_NEAR(c[r], cf[r], 1e-9 * std::max(1.0, std::abs(cf[r]))) << objective << " row " << r;
      for (int i = 0; i < 6; ++i) {
        const int q = measured[static_cast<size_t>(i)];
        const double via_full = jacf[static_cast<size_t>(r) * nf + q] / scale(full, q) * scale(part, i);
        EXPECT_NEAR(jac[static_cast<size_t>(r) * n + i], via_full, 1e-7 * std::max(1.0, std::abs(via_full)))
            << objective << " row " << r << " parameter " << i;
      }
    }
    // Central differences of the rows and of the objective.
    ExpectDerivativesMatchCentralDifferences(part, x, objective);
  }
}

// A design on the measured states: the optimiser's variables are the six
// gains, the unmeasured ones stay exactly 0, and the summary's controller
// reads the six signals only.
TEST(ControllerStructure, ADesignOnMeasuredStatesLeavesTheUnmeasuredGainsAtZero) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  DesignJobInput in;
  in.method = "max_decay";
  in.starts = 4;
  in.formulation.controller = WithoutDishBending();
  for (int i = 0; i < 8; ++i) in.verification.initial_deviation[i] = Tau2()(i);
  const DesignJobResult r = RunDesignJob(model, in);
  ASSERT_TRUE(r.success) << r.message;
  for (const DesignStart& st : r.starts) {
    EXPECT_EQ(st.initial_gains(3), 0.0) << st.origin;
    EXPECT_EQ(st.initial_gains(7), 0.0) << st.origin;
    if (st.gains.allFinite()) EXPECT_EQ(st.gains(3), 0.0) << st.origin;
  }
  EXPECT_EQ(r.gains_report(3), 0.0);
  EXPECT_EQ(r.gains_report(7), 0.0);
  EXPECT_EQ(r.controller_structure, "measured_states");
  EXPECT_EQ(r.controller.inputs, in.formulation.controller.measured_states);
  ASSERT_EQ(r.controller.d.cols(), 6);
  const std::vector<int> measured = {0, 1, 2, 4, 5, 6};
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(r.controller.d(0, i), -r.gains_si(measured[static_cast<size_t>(i)]));
  EXPECT_LT(r.constraint_violation, 1e-6);
  EXPECT_LE(r.linear.peak_torque_Nm, 30.0 * (1.0 + 1e-4));
}

}  // namespace
}  // namespace antenna
