// Output-feedback loops (design/output_feedback.h): a plant of any size
// closed by a controller linear in its parameters. Each number against an
// independent route: the closed loop against the StateSpaceSystem feedback
// of the realised controller, the eigenvalue gradients and the torque
// gradients against central differences, the torque against the matrix
// exponential, the peaks against a dense grid, and the state feedback's
// loop against the 4-DOF routines it generalises.

#include "design/output_feedback.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include "design/closed_loop_response.h"
#include "design/controller.h"
#include "design/torque_peaks.h"
#include "linear/linearization.h"
#include "linear/state_space.h"
#include "model/antenna_model.h"
#include "design_plants.h"

namespace antenna {
namespace {

DesignPlant Plant() { return testing_values::ConsistentPlantAt90(); }
Vector8d Tau2() { return testing_values::Tau2Design(); }

// The collocated design of problems/consistent/max-decay-collocated-30Nm.yaml
// (the gimbal angle and rate, report units) through a 20 rad/s roll-off: a
// stable 10-state loop with three oscillatory modes well damped.
const std::vector<std::string> kCollocated = {"th3_minus_alpha_rad", "th3_rate_rad_s"};
Eigen::VectorXd CollocatedGains() { return Eigen::Vector2d(6.567059194034644e-05, 0.002994966770596132); }

Eigen::VectorXd WithControllerStates(const Vector8d& z0, int nk) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(8 + nk);
  x.head(8) = z0;
  return x;
}

TEST(OutputFeedbackLoop, TheStateFeedbackLoopIsThe4DofClosedLoop) {
  const DesignPlant plant = Plant();
  const OutputFeedbackLoop loop = plant.StateFeedbackLoop();
  Vector8d g;
  g << -0.2456, 0.1869, 1.66e-3, 4.25e-3, 2.92e-3, 1.98e-2, 7.47e-3, 2.0e-3;
  // The same operations in the same order up to the LU of a dynamic matrix.
  EXPECT_LE((loop.ClosedLoopMatrix(g) - plant.ClosedLoopMatrix(g)).norm(), 1e-14 * plant.ClosedLoopMatrix(g).norm());
  const LoopEigen le = LoopEigenSensitivities(loop, g);
  const ClosedLoopEigen ce = ClosedLoopEigenSensitivities(plant, g);
  ASSERT_EQ(le.analysis.eigenvalues.size(), 8);
  EXPECT_LE((le.analysis.eigenvalues - ce.analysis.eigenvalues).norm(), 1e-13 * ce.analysis.eigenvalues.norm());
  // -s (psi^T b) (M phi) against -N (psi^T b) phi: one rounding of N apart.
  EXPECT_LE((le.gradients - Eigen::MatrixXcd(ce.gradients)).norm(), 1e-13 * ce.gradients.norm());
}

TEST(OutputFeedbackLoop, FilteredClosedLoopEqualsTheFeedbackOfTheRealisedController) {
  const DesignPlant plant = Plant();
  const LinearParametrization k = FilteredMeasurementParametrization(kCollocated, 20.0, plant.normalization_kgm2);
  const OutputFeedbackLoop loop = ClosedLoopOf(plant, k);
  ASSERT_EQ(loop.num_states(), 10);
  const Eigen::VectorXd p = CollocatedGains();
  const Eigen::MatrixXd a_cl = loop.ClosedLoopMatrix(p);
  // Route 2: the 4-DOF first-order form closed by K(s; p) as a system.
  const Eigen::MatrixXd by_state_matrix = ClosedLoopStateMatrix(plant, k.Realize(p));
  EXPECT_LE((a_cl - by_state_matrix).norm(), 1e-13 * a_cl.norm());
  // Route 3: Feedback of the two StateSpaceSystems by signal names.
  const StateSpaceSystem cl = Feedback(DesignPlantSystem(plant), k.Realize(p));
  EXPECT_LE((a_cl - cl.a).norm(), 1e-12 * a_cl.norm());
  // A roll-off at 1e4 rad/s is nearly the static feedback of the same
  // states: the plant's 8 eigenvalues move by O(|lambda| / omega_f).
  const LinearParametrization fast = FilteredMeasurementParametrization(kCollocated, 1e4, plant.normalization_kgm2);
  const Eigen::VectorXcd filtered = LoopEigenSensitivities(ClosedLoopOf(plant, fast), p).analysis.eigenvalues;
  Vector8d g = Vector8d::Zero();
  g(2) = p(0);
  g(6) = p(1);
  const Eigen::VectorXcd statics = ClosedLoopEigenSensitivities(plant, g).analysis.eigenvalues;
  for (Eigen::Index k8 = 0; k8 < statics.size(); ++k8) {
    double nearest = 1e300;
    for (Eigen::Index j = 0; j < filtered.size(); ++j) nearest = std::min(nearest, std::abs(filtered(j) - statics(k8)));
    EXPECT_LE(nearest, 2e-3 * std::max(1.0, std::abs(statics(k8)))) << statics(k8);
  }
}

TEST(OutputFeedbackLoop, EigenvalueGradientsEqualCentralDifferences) {
  const DesignPlant plant = Plant();
  for (const std::vector<std::string>& measured :
       {kCollocated, std::vector<std::string>{"th3_rate_rad_s"}}) {  // 10 and 9 states
    const OutputFeedbackLoop loop =
        ClosedLoopOf(plant, FilteredMeasurementParametrization(measured, 20.0, plant.normalization_kgm2));
    const Eigen::VectorXd p = measured.size() == 2 ? CollocatedGains() : Eigen::VectorXd::Constant(1, 0.003);
    const LoopEigen le = LoopEigenSensitivities(loop, p);
    ASSERT_EQ(le.analysis.eigenvalues.size(), loop.num_states());
    for (int i = 0; i < loop.num_parameters(); ++i) {
      // One step for all parameters, 1e-5 of the largest: a step of 1e-6 of
      // p0 = 6.6e-5 alone (6.6e-11) leaves the difference quotient with
      // rounding noise of 1e-15 |lambda| / h = 3e-4.
      const double h = 1e-5 * p.cwiseAbs().maxCoeff();
      Eigen::VectorXd pp = p, pm = p;
      pp(i) += h;
      pm(i) -= h;
      const Eigen::VectorXcd lp = LoopEigenSensitivities(loop, pp).analysis.eigenvalues;
      const Eigen::VectorXcd lm = LoopEigenSensitivities(loop, pm).analysis.eigenvalues;
      for (Eigen::Index k = 0; k < le.analysis.eigenvalues.size(); ++k) {
        // Simple eigenvalues move smoothly and keep their sorted place.
        const std::complex<double> fd = (lp(k) - lm(k)) / (2.0 * h);
        EXPECT_LE(std::abs(le.gradients(k, i) - fd), 1e-5 * std::max(1.0, std::abs(fd)))
            << "lambda " << le.analysis.eigenvalues(k) << " p" << i;
      }
    }
  }
}

TEST(OutputFeedbackLoop, TorqueEqualsTheMatrixExponentialAndItsGradientCentralDifferences) {
  const DesignPlant plant = Plant();
  const OutputFeedbackLoop loop =
      ClosedLoopOf(plant, FilteredMeasurementParametrization(kCollocated, 20.0, plant.normalization_kgm2));
  const Eigen::VectorXd p = CollocatedGains();
  const Eigen::VectorXd x0 = WithControllerStates(Tau2(), 2);
  const TorqueSamples u = LoopTorque(loop, p, x0, 30.0, 61, true);
  const Eigen::MatrixXd a_cl = loop.ClosedLoopMatrix(p);
  for (int i = 0; i < 61; i += 12) {
    const Eigen::VectorXd x = (a_cl * u.t[i]).exp() * x0;
    const double direct = -loop.scale * (p.transpose() * loop.m * x)(0);
    EXPECT_NEAR(u.torque_Nm[i], direct, 1e-9 * std::max(1.0, std::abs(direct))) << "t = " << u.t[i];
  }
  for (int l = 0; l < 2; ++l) {
    const double h = 1e-6 * std::abs(p(l));
    Eigen::VectorXd pp = p, pm = p;
    pp(l) += h;
    pm(l) -= h;
    const TorqueSamples up = LoopTorque(loop, pp, x0, 30.0, 61, false);
    const TorqueSamples um = LoopTorque(loop, pm, x0, 30.0, 61, false);
    for (int i = 0; i < 61; i += 5) {
      const double fd = (up.torque_Nm[i] - um.torque_Nm[i]) / (2.0 * h);
      EXPECT_NEAR(u.gradient[i](l), fd, 1e-5 * std::max(1.0, std::abs(fd))) << "t = " << u.t[i] << " p" << l;
    }
  }
}

TEST(OutputFeedbackLoop, TorquePeaksAreTheDenseMaximumWithTheEnvelopeGradient) {
  const DesignPlant plant = Plant();
  const OutputFeedbackLoop loop =
      ClosedLoopOf(plant, FilteredMeasurementParametrization(kCollocated, 20.0, plant.normalization_kgm2));
  const Eigen::VectorXd p = CollocatedGains();
  const Eigen::VectorXd x0 = WithControllerStates(Tau2(), 2);
  const std::vector<TorquePeak> peaks = LoopTorquePeaks(loop, p, x0, 60.0);
  ASSERT_FALSE(peaks.empty());
  const TorqueSamples dense = LoopTorque(loop, p, x0, 60.0, 600001, false);
  double dense_peak = 0.0;
  for (double v : dense.torque_Nm) dense_peak = std::max(dense_peak, std::abs(v));
  // The refined peak is at least every sample and above the densest one by
  // no more than its sampling error (1e-4 s steps).
  EXPECT_GE(std::abs(peaks.front().torque_Nm), dense_peak * (1.0 - 1e-12));
  EXPECT_LE(std::abs(peaks.front().torque_Nm), dense_peak * (1.0 + 1e-6));
  TorquePeakOptions no_gradient;
  no_gradient.with_gradient = false;
  const double sign = peaks.front().torque_Nm > 0.0 ? 1.0 : -1.0;
  for (int l = 0; l < 2; ++l) {
    const double h = 1e-6 * std::abs(p(l));
    Eigen::VectorXd pp = p, pm = p;
    pp(l) += h;
    pm(l) -= h;
    const double fd = (std::abs(LoopTorquePeaks(loop, pp, x0, 60.0, no_gradient).front().torque_Nm) -
                       std::abs(LoopTorquePeaks(loop, pm, x0, 60.0, no_gradient).front().torque_Nm)) /
                      (2.0 * h);
    EXPECT_NEAR(sign * peaks.front().gradient(l), fd, 1e-5 * std::max(1.0, std::abs(fd))) << "p" << l;
  }
}

TEST(OutputFeedbackLoop, BadLoopsAndControllersAreRefused) {
  const DesignPlant plant = Plant();
  EXPECT_THROW(FilteredMeasurementParametrization({"th9_rad"}, 20.0, 1.0), std::invalid_argument);
  EXPECT_THROW(FilteredMeasurementParametrization(kCollocated, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(FilteredMeasurementParametrization({"th1_rad", "th1_rad"}, 20.0, 1.0), std::invalid_argument);
  OutputFeedbackLoop loop = plant.StateFeedbackLoop();
  std::string error;
  EXPECT_TRUE(loop.IsValid(&error)) << error;
  loop.scale = 0.0;
  EXPECT_FALSE(loop.IsValid(&error));
  EXPECT_NE(error.find("normalisation"), std::string::npos) << error;
  loop = plant.StateFeedbackLoop();
  EXPECT_THROW(LoopTorque(loop, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(8), 10.0, 11, false),
               std::invalid_argument);
  EXPECT_THROW(LoopTorquePeaks(loop, Eigen::VectorXd::Zero(8), Eigen::VectorXd::Zero(9), 10.0), std::invalid_argument);
}

}  // namespace
}  // namespace antenna
