// Gain-vector regression: every design problem against tests/golden.
// Regenerate deliberately with `build/src/antenna golden --update` (it prints
// the old and new vectors side by side).

#include "drivers/golden.h"

#include <gtest/gtest.h>

#include "kinds/problem.h"
#include "drivers/run_job.h"

namespace antenna {
namespace {

const std::string kSource = ANTENNA_SOURCE_DIR;

TEST(Golden, EveryDesignProblemMatchesItsGoldenFile) {
  const std::vector<GoldenComparison> all = CheckGolden(kSource + "/tests/golden", kSource);
  EXPECT_GE(all.size(), 9u);
  bool has_fixed = false;
  for (const GoldenComparison& c : all) {
    EXPECT_TRUE(c.passed) << c.Table();
    has_fixed = has_fixed || c.fixed;
  }
  EXPECT_TRUE(has_fixed) << "the report's own gain vector must stay a golden entry";
}

// The golden tolerances are tight enough to see a change: a 1e-4 relative
// change of one model coefficient, N1 = 20 instead of 10, or a looser
// stopping tolerance each move the EIGOP gains by more than the golden
// tolerance of 1e-7 (the iteration stops at a relative object error of 1e-5).
Vector8d EigopGains(Problem p) {
  const nlohmann::json s = RunProblem(p).summary;
  return Vector8d(s["gains"]["report_units"].get<std::vector<double>>().data());
}

TEST(Golden, TolerancesSeeAChangedCoefficientOrDefault) {
  const Problem base = LoadProblem(kSource + "/problems/report-1992/eigop-10pct.yaml");
  const Vector8d g0 = EigopGains(base);
  Problem mass = base;
  mass.system.antenna.dish_mass_kg *= 1.0 + 1e-4;
  Problem steps = base;
  std::get<DesignJobInput>(steps.input).eigop.homotopy_steps = 20;
  Problem tolerance = base;
  std::get<DesignJobInput>(tolerance.input).eigop.tolerance = 1e-2;
  auto worst = [&](const Problem& p) {
    const Vector8d g = EigopGains(p);
    double w = 0.0;
    for (int i = 0; i < 8; ++i) w = std::max(w, std::abs(g(i) - g0(i)) / std::abs(g0(i)));
    return w;
  };
  EXPECT_GT(worst(mass), 1e-7);
  EXPECT_GT(worst(tolerance), 1e-7);
  EXPECT_GT(worst(steps), 1e-7);
}

// The engine's first-order check (design/kkt_check.h): a start at a KKT
// point that the multi-start reached is converged again when the design
// starts there, even when the solver stops on its budget at once (one
// evaluation: MAXEVAL_REACHED, formerly budget_exhausted).
// consistent/min-peak-torque-10pct: its best start is a KKT point
// (design/gain-design.md).
TEST(DesignKkt, AStartAtAKktPointEndsConverged) {
  Problem p = LoadProblem(kSource + "/problems/consistent/min-peak-torque-10pct.yaml", {"plots=false"});
  const nlohmann::json first = RunProblem(p).summary;
  const nlohmann::json* at_kkt = nullptr;
  for (const nlohmann::json& st : first["starts"])
    if (st.contains("kkt") && st["kkt"]["satisfied"].get<bool>() && st["constraint_violation"].get<double>() <= 1e-6)
      at_kkt = &st;
  ASSERT_NE(at_kkt, nullptr) << "no start of the multi-start ended at a KKT point";
  EXPECT_LE((*at_kkt)["kkt"]["stationarity"].get<double>(), 1e-4);
  EXPECT_GT((*at_kkt)["kkt"]["active_rows"].get<int>(), 0);
  DesignJobInput& in = std::get<DesignJobInput>(p.input);
  in.initial_gains = Vector8d((*at_kkt)["gains"].get<std::vector<double>>().data());
  in.starts = 1;
  in.solver.max_evaluations = 1;
  const nlohmann::json again = RunProblem(p).summary;
  ASSERT_EQ(again["starts"].size(), 1u);
  const nlohmann::json& st = again["starts"][0];
  EXPECT_EQ(st["solver_termination"], "MAXEVAL_REACHED");
  EXPECT_TRUE(st["kkt"]["satisfied"].get<bool>()) << st["solver_termination"];
  EXPECT_EQ(st["termination"], "converged") << st["solver_termination"];
  EXPECT_TRUE(again["success"].get<bool>()) << again["message"];
  // The same optimum: 1e-6 relative, above the solver's tolerance (1e-8)
  // on a peak found on the fine grid.
  const double objective = (*at_kkt)["objective"].get<double>();
  EXPECT_NEAR(again["objective"].get<double>(), objective, 1e-6 * objective);
}

}  // namespace
}  // namespace antenna
