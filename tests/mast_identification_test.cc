// Section 2.3: identification of the double-pendulum mast.

#include "model/mast_identification.h"

#include <gtest/gtest.h>

#include <cmath>

#include "jobs/identify_job.h"

namespace antenna {
namespace {

// The report's constants of section 2.3 ("For the constants:").
MastModelData ReportMast() { return {60.693, 15.931, 274.58, 3.150}; }
MastIdentificationTargets ReportTargets() { return {0.904, 7.001, 0.9029}; }

// A, B, C of T/mL^3 = A th1'^2 + B th2'^2 + C th1' th2', typed here from the
// kinetic energies (2.25.1)-(2.25.3) with the errata's corrected B, as an
// independent route to the library's mass matrix.
struct Abc {
  double a, b, c;
};
Abc ReportAbc(const MastModelData& d, double r) {
  const double mu = d.tip_mass_kg / (d.mass_per_length_kg_per_m * d.length_m);
  const double r1 = r + 1;
  return {r * r * r / (6 * r1 * r1 * r1) + r * r / (2 * r1 * r1 * r1) + mu * r * r / (2 * r1 * r1),
          1 / (6 * r1 * r1 * r1) +
              mu * (1 + std::pow(d.tip_offset_m * r1 / d.length_m, 2)) / (2 * r1 * r1),
          r / (2 * r1 * r1 * r1) + mu * r / (r1 * r1)};
}

TEST(MastIdentification, ReproducesTheReportsRoots) {
  const MastIdentificationSummary s = IdentifyMast(ReportMast(), ReportTargets());
  ASSERT_EQ(s.termination, IdentificationTermination::kConverged) << s.BriefReport();
  ASSERT_GE(s.selected, 0);
  const MastRoot& root = s.roots[s.selected];
  // Printed to 4 significant digits: one unit of the last one.
  EXPECT_NEAR(root.lambda1_Nm_per_rad, 1.867e6, 1e3);
  EXPECT_NEAR(root.lambda2_Nm_per_rad, 1.150e6, 1e3);
  EXPECT_NEAR(root.length_ratio, 3.237, 1e-3);
}

TEST(MastIdentification, ResidualsVanishAtEveryReportedRoot) {
  const MastIdentificationSummary s = IdentifyMast(ReportMast(), ReportTargets());
  ASSERT_FALSE(s.roots.empty());
  for (const MastRoot& r : s.roots) {
    const Eigen::Vector3d res = IdentificationResiduals(
        ReportMast(), ReportTargets(), r.lambda1_Nm_per_rad, r.lambda2_Nm_per_rad, r.length_ratio);
    // Relative residuals; the solver stops far below the targets' digits.
    EXPECT_LT(res.cwiseAbs().maxCoeff(), 1e-10) << "root R = " << r.length_ratio;
  }
}

TEST(MastIdentification, FindsMoreThanOneRootAndSelectsTheCantileverLikeOne) {
  IdentifyJobInput input;  // report data, computed targets
  const IdentifyJobResult r = RunIdentifyJob(input);
  const MastIdentificationSummary& s = r.identification;
  ASSERT_GE(s.roots.size(), 2u) << s.BriefReport();
  ASSERT_GE(s.selected, 0);
  // The other root (R near 0.91) bends link 1 an order of magnitude less in
  // mode 1 than the cantilever; the selected one is the report's.
  EXPECT_NEAR(s.roots[s.selected].length_ratio, 3.235, 2e-3);
  for (size_t i = 0; i < s.roots.size(); ++i) {
    if (static_cast<int>(i) == s.selected) continue;
    EXPECT_GT(s.roots[i].mode1_shape_mismatch, s.roots[s.selected].mode1_shape_mismatch);
  }
  EXPECT_FALSE(s.selection_reason.empty());
}

TEST(MastIdentification, RootSatisfiesThePrintedPolynomialAndCrossoverEquation) {
  const MastIdentificationSummary s = IdentifyMast(ReportMast(), ReportTargets());
  const MastRoot& root = s.roots[s.selected];
  const MastModelData d = ReportMast();
  const double n = d.mass_per_length_kg_per_m * std::pow(d.length_m, 3);
  const double l1 = root.lambda1_Nm_per_rad / n, l2 = root.lambda2_Nm_per_rad / n;
  const Abc abc = ReportAbc(d, root.length_ratio);
  // (2.37): (4AB - C^2) w^4 - 2((A+B+C) L2 + B L1) w^2 + L1 L2 = 0.
  auto poly = [&](double w) {
    const double w2 = w * w;
    return (4 * abc.a * abc.b - abc.c * abc.c) * w2 * w2 -
           2 * ((abc.a + abc.b + abc.c) * l2 + abc.b * l1) * w2 + l1 * l2;
  };
  const double scale = l1 * l2;
  EXPECT_NEAR(poly(0.904) / scale, 0.0, 1e-9);
  EXPECT_NEAR(poly(7.001) / scale, 0.0, 1e-9);
  // (2.41): (-2A w2^2 + L1 + L2)(k (R+1)/R - 1) + C w2^2 + L2 = 0.
  const double r = root.length_ratio, w2 = 7.001 * 7.001;
  const double crossover =
      (-2 * abc.a * w2 + l1 + l2) * (0.9029 * (r + 1) / r - 1) + abc.c * w2 + l2;
  EXPECT_NEAR(crossover / l2, 0.0, 1e-9);
}

TEST(MastIdentification, OptionsAreValidated) {
  MastIdentificationOptions options;
  std::string error;
  EXPECT_TRUE(options.IsValid(&error));
  options.initial_length_ratios = {};
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_FALSE(error.empty());
  options = {};
  options.initial_stiffnesses_Nm_per_rad = {1e6, -1.0};
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THROW(IdentifyMast(ReportMast(), ReportTargets(), options), std::invalid_argument);
}

TEST(MastIdentification, AStarvedSolverGivesNoRootNotASilentSuccess) {
  MastIdentificationOptions options;
  options.initial_length_ratios = {20.0};
  options.initial_stiffnesses_Nm_per_rad = {1e5};
  options.max_iterations = 1;  // one step from far away cannot reach 1e-10
  const MastIdentificationSummary s = IdentifyMast(ReportMast(), ReportTargets(), options);
  EXPECT_EQ(s.termination, IdentificationTermination::kNoRoot);
  EXPECT_TRUE(s.roots.empty());
  EXPECT_EQ(s.selected, -1);
}

}  // namespace
}  // namespace antenna
