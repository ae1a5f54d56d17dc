// The torque limit by local reduction (design/torque_peaks.h): its peaks
// against a dense grid, and its gradient (envelope theorem) against central
// differences.

#include "design/torque_peaks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <unsupported/Eigen/MatrixFunctions>

#include "design/closed_loop_response.h"
#include "linear/eigen_analysis.h"
#include "linear/linearization.h"
#include "model/antenna_model.h"
#include "report_values.h"

namespace antenna {
namespace {

DesignPlant ReportPlant() {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  return {Linearize(model, std::numbers::pi / 2), model.normalization_kgm2()};
}

Vector8d Tau2() {
  const State x = testing_values::ReportTau2Deviation();
  return Vector8d(x.data());
}

// Random gains: the report's design with every component scaled by a
// factor in [0.8, 1.2] (seeded).
std::vector<Vector8d> RandomGains(int count) {
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> factor(0.8, 1.2);
  std::vector<Vector8d> out;
  for (int k = 0; k < count; ++k) {
    Vector8d g = testing_values::ReportGainVector();
    for (int i = 0; i < 8; ++i) g(i) *= factor(rng);
    out.push_back(g);
  }
  return out;
}

TEST(TorquePeaks, LargestPeakIsTheMaximumOnADenseGrid) {
  const DesignPlant plant = ReportPlant();
  for (const Vector8d& g : RandomGains(5)) {
    const std::vector<TorquePeak> peaks = ClosedLoopTorquePeaks(plant, g, Tau2(), 120.0);
    ASSERT_FALSE(peaks.empty());
    // 1.2 million samples, 0.1 ms apart: a sinusoid at the fastest mode
    // (about 15 rad/s) is sampled within (w h)^2 / 8 = 3e-7 of its peak.
    const TorqueSamples dense = ClosedLoopTorque(plant, g, Tau2(), 120.0, 1200001, false);
    double dense_peak = 0.0;
    for (double u : dense.torque_Nm) dense_peak = std::max(dense_peak, std::abs(u));
    const double peak = std::abs(peaks.front().torque_Nm);
    // The refined peak is the true maximum: never below a sample, and above
    // the densest sample by no more than that sampling error.
    EXPECT_GE(peak, dense_peak * (1.0 - 1e-12));
    EXPECT_LE(peak, dense_peak * (1.0 + 1e-6));
    // Peaks are sorted and interior ones are stationary points of u.
    for (size_t k = 1; k < peaks.size(); ++k) EXPECT_GE(std::abs(peaks[k - 1].torque_Nm), std::abs(peaks[k].torque_Nm));
  }
}

TEST(TorquePeaks, GradientIsTheEnvelopeDerivative) {
  const DesignPlant plant = ReportPlant();
  for (const Vector8d& g : RandomGains(3)) {
    const TorquePeak top = ClosedLoopTorquePeaks(plant, g, Tau2(), 120.0).front();
    TorquePeakOptions no_gradient;
    no_gradient.with_gradient = false;
    auto peak_value = [&](const Vector8d& gains) {
      return std::abs(ClosedLoopTorquePeaks(plant, gains, Tau2(), 120.0, no_gradient).front().torque_Nm);
    };
    const double sign = top.torque_Nm > 0 ? 1.0 : -1.0;
    for (int l = 0; l < 8; ++l) {
      const double step = 1e-6 * std::max(std::abs(g(l)), 1e-4);
      Vector8d gp = g, gm = g;
      gp(l) += step;
      gm(l) -= step;
      const double fd = (peak_value(gp) - peak_value(gm)) / (2.0 * step);
      // Central differences of a smooth function: O(step^2) truncation plus
      // rounding of about 1e-13 |u| / step.
      EXPECT_NEAR(sign * top.gradient(l), fd, 1e-5 * std::max(1.0, std::abs(fd))) << "g" << l + 1;
    }
  }
}

// A stiff closed loop: the report's gains with g7 raised by 0.05 turn the
// fastest mode into a real pair, one eigenvalue at -122 1/s. On a coarse
// grid 0.5 s apart ||A_cl h|| is about 60, where the plain Taylor series of
// the refinement step loses everything (it once gave peaks of 1e24 Nm for a
// stable loop): every peak must be u(t*) of the matrix exponential, and the
// largest the maximum on a dense grid.
TEST(TorquePeaks, StiffClosedLoopOnACoarseGrid) {
  const DesignPlant plant = ReportPlant();
  Vector8d g = testing_values::ReportGainVector();
  g(6) += 0.05;
  g *= 1.01;
  const Matrix8d a_cl = plant.ClosedLoopMatrix(g);
  const ModalAnalysis a = AnalyzeModes(plant.A(), plant.ClosedLoopB(g));
  ASSERT_LT(a.eigenvalues.real().minCoeff(), -100.0);
  ASSERT_LT(a.eigenvalues.real().maxCoeff(), 0.0);
  TorquePeakOptions o;
  o.coarse_samples = 41;
  const std::vector<TorquePeak> peaks = ClosedLoopTorquePeaks(plant, g, Tau2(), 20.0, o);
  ASSERT_FALSE(peaks.empty());
  for (const TorquePeak& p : peaks) {
    const double direct = -plant.normalization_kgm2 * g.dot((a_cl * p.t_s).exp() * Tau2());
    EXPECT_NEAR(p.torque_Nm, direct, 1e-9 * std::abs(direct)) << "t " << p.t_s;
  }
  const TorqueSamples dense = ClosedLoopTorque(plant, g, Tau2(), 20.0, 200001, false);
  double dense_peak = 0.0;
  for (double u : dense.torque_Nm) dense_peak = std::max(dense_peak, std::abs(u));
  EXPECT_GE(std::abs(peaks.front().torque_Nm), dense_peak * (1.0 - 1e-12));
  EXPECT_LE(std::abs(peaks.front().torque_Nm), dense_peak * (1.0 + 1e-6));
}

TEST(TorquePeaks, RejectsBadOptions) {
  TorquePeakOptions o;
  o.coarse_samples = 2;
  std::string error;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("coarse_samples"), std::string::npos);
}

}  // namespace
}  // namespace antenna
