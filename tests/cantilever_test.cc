// Section 2.2: the cantilever with tip mass and rotary inertia.

#include "model/cantilever.h"

#include <gtest/gtest.h>

#include <cmath>

namespace antenna {
namespace {

// The report prints the table of 2.2 to 3 decimals: one unit of that digit.
constexpr double kTableTolerance = 1e-3;
// Two routes to the same analytic function: only rounding separates them.
constexpr double kSameFunctionTolerance = 1e-9;

// The report's closed form (2.8), typed independently of the library's
// determinant: 1 + cos cosh + (M w^2/EI a^3)(cos sinh - sin cosh)
//   - (Ip w^2/EI a)(cos sinh + sin cosh) + (M Ip w^2/EI m)(1 - cos cosh).
double ReportFrequencyEquation(const CantileverBeam& b, double w) {
  const double EI = b.bending_stiffness_Nm2, m = b.mass_per_length_kg_per_m;
  const double a = std::pow(w * w * m / EI, 0.25), aL = a * b.length_m;
  const double c = std::cos(aL), s = std::sin(aL), ch = std::cosh(aL), sh = std::sinh(aL);
  const double M = b.tip.mass_kg, J = b.tip.inertia_kgm2;
  return 1 + c * ch + (M * w * w / (EI * a * a * a)) * (c * sh - s * ch) -
         (J * w * w / (EI * a)) * (c * sh + s * ch) + (M * J * w * w / (EI * m)) * (1 - c * ch);
}

CantileverBeam ReportBeam(double mass_per_length, TipLoad tip) {
  const MastDataParameters d;
  return {d.length_m, d.bending_stiffness_Nm2, mass_per_length, tip};
}

TEST(Cantilever, FrequencyFunctionEqualsTheReportsClosedForm) {
  const MastDataParameters data;
  const MastIdealization mast = IdealizeMast(data);
  for (const TipLoad tip : {TipLoad{0, 0}, TipLoad{mast.tip_mass_kg, 0},
                            TipLoad{0, mast.tip_inertia_kgm2},
                            TipLoad{mast.tip_mass_kg, mast.tip_inertia_kgm2}}) {
    const CantileverBeam beam = ReportBeam(mast.mass_per_length_mean, tip);
    for (double w : {0.3, 0.9, 2.0, 5.5, 7.0, 12.0}) {
      const double ours = FrequencyFunction(beam, w);
      const double report = ReportFrequencyEquation(beam, w);
      EXPECT_NEAR(ours, report, kSameFunctionTolerance * std::max(1.0, std::abs(report)))
          << "tip mass " << tip.mass_kg << ", inertia " << tip.inertia_kgm2 << ", omega " << w;
    }
  }
}

TEST(Cantilever, BareBeamRootsAreTheClassicalOnes) {
  // omega = (aL)^2 for EI = m = L = 1; aL = 1.8751040687, 4.6940911330
  // (Blevins, Formulas for natural frequency and mode shape, table 8-1).
  const CantileverBeam unit{1.0, 1.0, 1.0, {}};
  const std::vector<double> w = NaturalFrequencies(unit, 3);
  EXPECT_NEAR(std::sqrt(w[0]), 1.8751040687, 1e-9);
  EXPECT_NEAR(std::sqrt(w[1]), 4.6940911330, 1e-9);
  EXPECT_NEAR(std::sqrt(w[2]), 7.8547574382, 1e-9);
}

TEST(Cantilever, ModeShapeSatisfiesBothFreeEndConditions) {
  const MastDataParameters data;
  const MastIdealization mast = IdealizeMast(data);
  const CantileverBeam beam =
      ReportBeam(mast.mass_per_length_mode2, {mast.tip_mass_kg, mast.tip_inertia_kgm2});
  const double L = beam.length_m, EI = beam.bending_stiffness_Nm2;
  for (double w : NaturalFrequencies(beam, 2)) {
    // Derivatives of Phi by central differences: an independent check of
    // (2.9), (2.9a) and the frequency equation together.
    const double h = 1e-2;
    auto phi = [&](double x) { return ModeShape(beam, w, x); };
    const double d1 = (phi(L + h) - phi(L - h)) / (2 * h);
    const double d2 = (phi(L + h) - 2 * phi(L) + phi(L - h)) / (h * h);
    const double d3 = (phi(L + 2 * h) - 2 * phi(L + h) + 2 * phi(L - h) - phi(L - 2 * h)) /
                      (2 * h * h * h);
    const double moment = EI * d2, inertia = beam.tip.inertia_kgm2 * w * w * d1;
    const double shear = EI * d3, mass = -beam.tip.mass_kg * w * w * phi(L);
    // Finite differences of step h: truncation error O(h^2) relative.
    EXPECT_NEAR(moment, inertia, 1e-3 * std::abs(inertia)) << "omega " << w;
    EXPECT_NEAR(shear, mass, 1e-3 * std::abs(mass)) << "omega " << w;
  }
}

TEST(Cantilever, TableOfSection22) {
  const MastDataParameters data;
  const MastIdealization mast = IdealizeMast(data);
  const std::vector<TipCase> cases = TipCases(data, mast);
  ASSERT_EQ(cases.size(), 4u);
  const double report[4][2] = {{1.294, 9.022}, {0.905, 7.162}, {1.291, 8.664}, {0.904, 7.001}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(cases[i].omega1_rad_s, report[i][0], kTableTolerance) << "case " << i;
    EXPECT_NEAR(cases[i].omega2_rad_s, report[i][1], kTableTolerance) << "case " << i;
  }
}

TEST(Cantilever, IdealizationOfSection22) {
  const MastIdealization mast = IdealizeMast(MastDataParameters{});
  // Printed to three decimals (17.623, 14.238, 15.931 kg/m; 3.150 m).
  EXPECT_NEAR(mast.mass_per_length_mode1, 17.623, 1e-3);
  EXPECT_NEAR(mast.mass_per_length_mode2, 14.238, 1e-3);
  EXPECT_NEAR(mast.mass_per_length_mean, 15.931, 1e-3);
  EXPECT_NEAR(mast.tip_offset_m, 3.150, 1e-3);
  EXPECT_DOUBLE_EQ(mast.tip_mass_kg, 274.585);
  // The report prints Ip = 2725.777; its own data give 2725.960 (a slip).
  EXPECT_NEAR(mast.tip_inertia_kgm2, 2725.960, 1e-3);
}

TEST(Cantilever, CrossoverPointsOfTheSecondMode) {
  const MastIdealization mast = IdealizeMast(MastDataParameters{});
  const CantileverBeam bare = ReportBeam(mast.mass_per_length_mode2, {});
  const CantileverBeam loaded =
      ReportBeam(mast.mass_per_length_mode2, {mast.tip_mass_kg, mast.tip_inertia_kgm2});
  // Printed 0.783 L and 0.9029 L: one unit of the last digit.
  EXPECT_NEAR(CrossoverPoint(bare, NaturalFrequencies(bare, 2)[1]), 0.783, 1e-3);
  EXPECT_NEAR(CrossoverPoint(loaded, NaturalFrequencies(loaded, 2)[1]), 0.9029, 1e-4);
  // The classical node of a bare cantilever's second mode is at 0.7834 L.
  EXPECT_NEAR(CrossoverPoint(bare, NaturalFrequencies(bare, 2)[1]), 0.78345, 5e-5);
  // The first mode has no crossover.
  EXPECT_LT(CrossoverPoint(loaded, NaturalFrequencies(loaded, 1)[0]), 0.0);
}

}  // namespace
}  // namespace antenna
