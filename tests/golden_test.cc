// Gain-vector regression: every design problem against tests/golden.
// Regenerate deliberately with `build/src/antenna golden --update` (it prints
// the old and new vectors side by side).

#include "drivers/golden.h"

#include <gtest/gtest.h>

#include "io/problem.h"
#include "drivers/run_job.h"

namespace antenna {
namespace {

const std::string kSource = ANTENNA_SOURCE_DIR;

TEST(Golden, EveryDesignProblemMatchesItsGoldenFile) {
  const std::vector<GoldenComparison> all = CheckGolden(kSource + "/tests/golden", kSource);
  EXPECT_GE(all.size(), 7u);
  bool has_fixed = false;
  for (const GoldenComparison& c : all) {
#ifndef NDEBUG
    if (c.optimized_build_only) continue;  // see the file's why_optimized_build_only
#endif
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

}  // namespace
}  // namespace antenna
