// The controller concept (design/controller.h): the state feedback as a
// state-space system, its closed loop against the design plant's own
// (two routes to one matrix), a dynamic controller's, and the derivatives.

#include "design/controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>

#include <Eigen/Eigenvalues>

#include "linear/linearization.h"
#include "model/antenna_model.h"
#include "report_values.h"

namespace antenna {
namespace {

DesignPlant Plant() {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  return {Linearize(model, M_PI / 2), model.normalization_kgm2()};
}

TEST(Controller, StateFeedbackIsAStaticSystemOfTheEightStates) {
  const DesignPlant plant = Plant();
  const Vector8d g = testing_values::ReportGainVector();
  const GainStructure structure = StateFeedbackStructure(plant.normalization_kgm2);
  const StateSpaceSystem k = structure.Realize(g);
  std::string error;
  ASSERT_TRUE(k.IsValid(&error)) << error;
  EXPECT_EQ(k.num_states(), 0);
  EXPECT_EQ(k.num_inputs(), 8);
  EXPECT_EQ(k.num_outputs(), 1);
  EXPECT_EQ(k.inputs, DesignStateNames());
  EXPECT_EQ(k.outputs.at(0), kMotorTorqueName);
  // u = -m L^3 g^T z (5.37): D_k in SI units.
  for (int i = 0; i < 8; ++i) EXPECT_DOUBLE_EQ(k.d(0, i), -plant.normalization_kgm2 * g(i));
  EXPECT_THROW(structure.Realize(Eigen::VectorXd::Zero(7)), std::invalid_argument);
}

// The closed loop built from the controller's D_k equals the design
// plant's A^-1 B(g) (closed_loop.h builds B(g) from g directly).
TEST(Controller, ClosedLoopOfTheStateFeedbackEqualsTheDesignPlants) {
  const DesignPlant plant = Plant();
  const Vector8d g = testing_values::ReportGainVector();
  const Eigen::MatrixXd from_controller =
      ClosedLoopStateMatrix(plant, StateFeedbackStructure(plant.normalization_kgm2).Realize(g));
  const Matrix8d direct = plant.ClosedLoopMatrix(g);
  // Two LU solves of the same 8x8 system with right-hand sides that differ
  // in rounding only (B0 + b D vs B0 - m L^3 b g^T).
  EXPECT_LE((from_controller - direct).cwiseAbs().maxCoeff(), 1e-12 * direct.cwiseAbs().maxCoeff());
}

// A controller state that neither sees nor drives the loop adds its own
// eigenvalue and leaves the others: the closed loop's spectrum is the
// state feedback's and A_k's.
TEST(Controller, ADecoupledControllerStateAddsItsEigenvalueOnly) {
  const DesignPlant plant = Plant();
  const Vector8d g = testing_values::ReportGainVector();
  StateSpaceSystem k = StateFeedbackController(plant.normalization_kgm2 * g);
  k.a = Eigen::MatrixXd::Constant(1, 1, -5.0);
  k.b = Eigen::MatrixXd::Zero(1, 8);
  k.c = Eigen::MatrixXd::Zero(1, 1);
  k.states = {"filter"};
  const Eigen::VectorXcd with = Eigen::EigenSolver<Eigen::MatrixXd>(ClosedLoopStateMatrix(plant, k)).eigenvalues();
  const Eigen::VectorXcd without = Eigen::EigenSolver<Eigen::MatrixXd>(plant.ClosedLoopMatrix(g)).eigenvalues();
  ASSERT_EQ(with.size(), 9);
  const auto has = [&](std::complex<double> l) {
    return std::any_of(with.begin(), with.end(), [&](std::complex<double> v) { return std::abs(v - l) < 1e-9; });
  };
  EXPECT_TRUE(has(-5.0));
  for (const std::complex<double>& l : without) EXPECT_TRUE(has(l)) << l;
}

TEST(Controller, DerivativesEqualCentralDifferences) {
  const GainStructure structure = StateFeedbackStructure(3.6e6);
  const Eigen::VectorXd p = testing_values::ReportGainVector();
  for (int i = 0; i < 8; ++i) {
    const double h = 1e-6;
    Eigen::VectorXd pp = p, pm = p;
    pp(i) += h;
    pm(i) -= h;
    const Eigen::MatrixXd fd = (structure.Realize(pp).d - structure.Realize(pm).d) / (2 * h);
    // D is linear in p: the difference is exact up to rounding of 3.6e6 g.
    EXPECT_LE((structure.Derivative(p, i).d - fd).cwiseAbs().maxCoeff(), 1e-3) << i;
  }
}

TEST(Controller, ControllersOfOtherSignalsAreRefused) {
  const DesignPlant plant = Plant();
  StateSpaceSystem k = StateFeedbackController(Vector8d::Ones());
  k.inputs[0] = "x_top_m";
  EXPECT_THROW(ClosedLoopStateMatrix(plant, k), std::invalid_argument);
  k = StateFeedbackController(Vector8d::Ones());
  k.d(0, 3) = std::numeric_limits<double>::quiet_NaN();
  std::string error;
  EXPECT_FALSE(k.IsValid(&error));
  k = StateFeedbackController(Vector8d::Ones());
  k.b = Eigen::MatrixXd::Zero(1, 8);  // a B row without a state
  EXPECT_FALSE(k.IsValid(&error));
}

}  // namespace
}  // namespace antenna
