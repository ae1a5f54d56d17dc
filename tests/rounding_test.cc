// Which answers move with rounding (design/gain-design.md, "Rounding"): the
// post-maneuver state z0 perturbed by 1 to 4 ulps per entry, the default
// multi-start (16 starts, LD_SLSQP). A problem with one optimum that every
// start reaches gives the same design to rounding; a multimodal or
// non-smooth one (max_decay with all 8 states: 0.80 to 1.24 1/s over 11
// such perturbations) does not, and its summary says so: its best is
// reached by one start.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"

namespace antenna {
namespace {

const std::string kSource = ANTENNA_SOURCE_DIR;

class Rounding : public testing::CliTest {
 protected:
  Rounding() : CliTest("antenna-rounding-") {}

  // The design of `problem` (and `sets`) from z0 perturbed with `seed`
  // (seed 0: z0 itself, as the own maneuver gives it).
  nlohmann::json Design(const std::string& problem, const std::vector<double>& z0, int seed,
                        const std::string& sets = "") {
    std::mt19937 rng(seed);
    std::ostringstream state;
    state.precision(17);
    state << "[";
    for (size_t i = 0; i < z0.size(); ++i) {
      double x = z0[i];
      if (seed != 0) {
        const int ulps = 1 + static_cast<int>(rng() % 4);
        for (int k = 0; k < ulps; ++k) x = std::nextafter(x, (rng() % 2) ? INFINITY : -INFINITY);
      }
      state << (i ? ", " : "") << x;
    }
    state << "]";
    const auto out = dir_ / ("out-" + std::to_string(seed));
    EXPECT_EQ(Antenna("run " + problem + " --no-plots --quiet " + sets + " --set 'verification.initial_state=" +
                      state.str() + "' --out " + out.string()),
              0)
        << Err();
    return Summary(out);
  }

  void ExpectStable(const std::string& problem, const std::string& sets) {
    const auto own = dir_ / "own";
    ASSERT_EQ(Antenna("run " + problem + " --no-plots --quiet " + sets + " --out " + own.string()), 0) << Err();
    const nlohmann::json base = Summary(own);
    const std::vector<double> z0 = base["post_maneuver_state"].get<std::vector<double>>();
    const double objective = base["objective"].get<double>();
    // Every start reaches it (min_norm 15 of 16 KKT starts, the collocated
    // max_decay 16 of 16).
    EXPECT_GE(base["best_reached_by_starts"].get<int>(), 8);
    for (int seed = 1; seed <= 3; ++seed) {
      const nlohmann::json s = Design(problem, z0, seed, sets);
      // Measured: 4e-13 (min_norm) and 8e-13 (collocated max_decay)
      // relative over 6 perturbations; 1e-9 leaves room for the solver's
      // path, not for another optimum.
      EXPECT_NEAR(s["objective"].get<double>(), objective, 1e-9 * std::abs(objective)) << "seed " << seed;
    }
  }
};

TEST_F(Rounding, AnOptimumEveryStartReachesDoesNotMove) {
  ExpectStable(kSource + "/problems/consistent/max-decay-collocated-30Nm.yaml", "");
  ExpectStable(kSource + "/problems/consistent/min-peak-torque-10pct.yaml",
               "--set design.method=min_norm");
}

TEST_F(Rounding, AMultimodalAnswerSaysItHangsOnOneStart) {
  // The 8-state max_decay: its best (1.1005 1/s) is one start's.
  const auto out = dir_ / "out";
  ASSERT_EQ(Antenna("run " + kSource + "/problems/consistent/max-decay-30Nm.yaml --no-plots --quiet --out " +
                    out.string()),
            0)
      << Err();
  const nlohmann::json s = Summary(out);
  EXPECT_EQ(s["best_reached_by_starts"].get<int>(), 1);
}

}  // namespace
}  // namespace antenna
