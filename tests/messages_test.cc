// The messages of bad input, as the CLI prints them (issue 31, items 9 and
// 15 to 18): values that were in range but ended in an internal error, the
// summary's record of what a job ran with, the override a message names,
// the value a bound's message shows, and the keys an unknown key is told.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"

namespace {

namespace fs = std::filesystem;
const std::string kSource = ANTENNA_SOURCE_DIR;
const std::string kProblems = kSource + "/problems";
const std::string kMaxDamping = kProblems + "/consistent/max-damping-30Nm.yaml";
const std::string kResponse = kProblems + "/report-1992/active-damping.yaml";
const std::string kFeCantilever = kProblems + "/report-1992/fe-cantilever.yaml";
const std::string kFeResponse = kProblems + "/fe/spillover-free-gimbal.yaml";

class Messages : public antenna::testing::CliTest {
 protected:
  Messages() : CliTest("antenna-messages-") {}
};

// Item 9: each was in range and exited 1; now the range is what runs and
// the value is bad input at its key.
TEST_F(Messages, InRangeValuesThatCouldNotRunAreBadInputAtTheirKey) {
  struct Case {
    std::string file, set, message;
  };
  const Case cases[] = {
      {kMaxDamping, "verification.horizon_s=1e-300", "verification.horizon_s: must be in [0.01, 1e5] s (found 1e-300)"},
      {kResponse, "response.horizon_s=1e-300", "response.horizon_s: must be in [0.01, 1e5] s (found 1e-300)"},
      {kFeResponse, "fe_modes.response.horizon_s=1e-300",
       "fe_modes.response.horizon_s: must be in [0.01, 1e4] s (found 1e-300)"},
      {kFeResponse, "fe_modes.response.saturation_Nm=1e-300",
       "fe_modes.response.saturation_Nm: must be in [0.001, 1e4] Nm (found 1e-300)"},
      {kFeResponse, "fe_modes.response.saturation_Nm=5e-324",
       "fe_modes.response.saturation_Nm: must be in [0.001, 1e4] Nm (found 5e-324)"},
      {kMaxDamping, "design.max_torque_Nm=5e-324", "design.max_torque_Nm: must be in [0.001, 1e4] Nm (found 5e-324)"},
      {kMaxDamping, "design.samples=2", "design.samples: must be between 3 and 20001 (found 2)"},
  };
  for (const Case& c : cases) ExpectBadInput("run " + c.file + " --set " + c.set, "--set " + c.set + ": " + c.message);
}

// Item 9: modes and convergence_modes each in range, their sum above the
// Lanczos iteration's limit: at fe_modes.modes, naming the sum.
TEST_F(Messages, TheFeModesSumIsBoundAtItsKey) {
  const std::string mesh = "run " + kFeCantilever + " --set fe_modes.mesh.elements=600";
  ExpectBadInput(mesh + " --set fe_modes.modes=999 --set fe_modes.convergence_modes=2",
                 "fe_modes.modes: modes + convergence_modes must be at most 1000, found 999 + 2 = 1001");
  // Each range leaves room for the other's least value.
  ExpectBadInput(mesh + " --set fe_modes.modes=1000 --set fe_modes.convergence_modes=1",
                 "--set fe_modes.modes=1000: fe_modes.modes: must be between 4 (the 4-DOF model's modes) and 999 "
                 "(found 1000)");
  ExpectBadInput(mesh + " --set fe_modes.modes=4 --set fe_modes.convergence_modes=1000",
                 "--set fe_modes.convergence_modes=1000: fe_modes.convergence_modes: must be between 1 and 996 "
                 "(found 1000)");
}

// Item 9: the new lower ends run.
TEST_F(Messages, TheShortestHorizonRuns) {
  const fs::path out = dir_ / "out";
  const int code = Antenna("run " + kResponse + " --no-plots --set response.horizon_s=0.01 --set "
                           "response.output_points=100000 --out " + out.string());
  EXPECT_TRUE(code == 0 || code == 3) << code << "\n" << Err();
  EXPECT_TRUE(fs::exists(out / "summary.json")) << Err();
}

// Item 9: at the smallest FE motor limit the FE slew takes more steps than
// allowed; that is the job's result (exit 3, its termination), not an
// internal error (it was exit 1, "the FE slew: more than max_steps ...").
TEST_F(Messages, AnFeSlewThatDoesNotEndIsTheJobsFailure) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Antenna("run " + kFeResponse + " --no-plots --set fe_modes.response.saturation_Nm=0.001 --out " +
                    out.string()),
            3)
      << Err();
  EXPECT_NE(Err().find("the FE slew ended with max_steps: "), std::string::npos) << Err();
  const nlohmann::json s = Summary(out);
  EXPECT_EQ(s["termination"], "max_steps");
  EXPECT_FALSE(s["slew"]["completed"].get<bool>());
  EXPECT_EQ(s["resolved_options"]["fe_modes"]["response"]["saturation_Nm"], 0.001);
  EXPECT_TRUE(fs::exists(out / "frequencies.csv"));
  EXPECT_FALSE(fs::exists(out / "response.csv"));
  for (const auto& c : s["controllers"]) EXPECT_FALSE(c.contains("response")) << c.dump();
}

// Item 15: the report-1992 variant's summary names the link lengths it used.
TEST_F(Messages, TheReportVariantsResolvedModelHasItsLinkLengths) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Antenna("run " + kProblems + "/report-1992/modes-free.yaml --no-plots --out " + out.string()), 0) << Err();
  const nlohmann::json s = Summary(out);
  ASSERT_TRUE(s["resolved_model"]["mast"].contains("listing_link_lengths_m")) << s["resolved_model"].dump();
  EXPECT_EQ(s["resolved_model"]["mast"]["listing_link_lengths_m"], nlohmann::json::array({46.575, 14.118}));
  const fs::path given = dir_ / "given";
  ASSERT_EQ(Antenna("run " + kProblems + "/report-1992/modes-free.yaml --no-plots --set "
                    "model.mast.listing_link_lengths_m=[46,14.5] --out " + given.string()),
            0)
      << Err();
  EXPECT_EQ(Summary(given)["resolved_model"]["mast"]["listing_link_lengths_m"], nlohmann::json::array({46.0, 14.5}));
  const fs::path consistent = dir_ / "consistent";
  ASSERT_EQ(Antenna("run " + kProblems + "/consistent/modes-free.yaml --no-plots --out " + consistent.string()), 0)
      << Err();
  EXPECT_FALSE(Summary(consistent)["resolved_model"]["mast"].contains("listing_link_lengths_m"));
}

// Item 15: an fe_modes job stopped by the time limit records its options.
TEST_F(Messages, AnFeModesJobAtTheTimeLimitHasItsResolvedOptions) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Antenna("run " + kFeResponse + " --no-plots --time-limit 0.001 --out " + out.string()), 3) << Err();
  const nlohmann::json s = Summary(out);
  EXPECT_EQ(s["termination"], "time_limit");
  ASSERT_TRUE(s.contains("resolved_options")) << s.dump();
  EXPECT_EQ(s["resolved_options"]["fe_modes"]["modes"], 60);
  EXPECT_EQ(s["resolved_options"]["fe_modes"]["response"]["horizon_s"], 120.0);
}

// Item 15: the slew design's search integrator is in its resolved options.
TEST_F(Messages, TheSlewDesignsSearchIntegratorIsResolved) {
  const fs::path out = dir_ / "out";
  const int code = Antenna("run " + kProblems + "/slew/report-switches3-eigop.yaml --no-plots --time-limit 0.001 "
                           "--set 'design.integrator={rtol: 1e-7}' --out " + out.string());
  ASSERT_TRUE(code == 0 || code == 3) << Err();
  const nlohmann::json s = Summary(out);
  ASSERT_TRUE(s.contains("resolved_options")) << s.dump();
  ASSERT_TRUE(s["resolved_options"]["design"].contains("integrator")) << s["resolved_options"].dump();
  EXPECT_EQ(s["resolved_options"]["design"]["integrator"]["rtol"], 1e-7);
  EXPECT_TRUE(s["resolved_options"]["design"]["integrator"].contains("atol"));
}

// Item 16: the override named is the one that set the failing value.
TEST_F(Messages, TheOverrideNamedIsTheOneThatFailed) {
  ExpectBadInput("run " + kMaxDamping + " --set design.samples=601 --set design.samples=1",
                 "--set design.samples=1: design.samples: must be between 3 and 20001 (found 1)");
  ExpectBadInput("run " + kProblems + "/report-1992/modes-free.yaml --set 'model.gimbal={damping_Nms_per_rad: 0}' "
                 "--set model.gimbal.damping_Nms_per_rad=-1",
                 "--set model.gimbal.damping_Nms_per_rad=-1: model.gimbal.damping_Nms_per_rad: ");
  // A map written after the key replaces it: the map is named.
  ExpectBadInput("run " + kProblems + "/report-1992/modes-free.yaml --set model.gimbal.damping_Nms_per_rad=0 "
                 "--set 'model.gimbal={damping_Nms_per_rad: -1}'",
                 "--set model.gimbal={damping_Nms_per_rad: -1}: model.gimbal.damping_Nms_per_rad: ");
}

// Item 17: "(found X)" even where X's text is part of the bound's.
TEST_F(Messages, TheFoundValueIsShownWhenTheBoundHoldsItsDigits) {
  struct Case {
    std::string file, set, message;
  };
  const Case cases[] = {
      {kMaxDamping, "design.max_peaks=0", "design.max_peaks: must be between 1 and 1000 (found 0)"},
      {kMaxDamping, "design.samples=1", "design.samples: must be between 3 and 20001 (found 1)"},
      {kResponse, "response.output_points=1", "response.output_points: must be between 2 and 1e5 (found 1)"},
      {kFeCantilever, "fe_modes.mesh.elements=0", "fe_modes.mesh.elements: must be between 1 and 2000 (found 0)"},
      {kResponse, "integrator.rtol=-1", "integrator.rtol: must be in [1e-15, 1) (found -1)"},
      {kResponse, "integrator.atol=0", "integrator.atol: must be in [1e-300, 1) (found 0)"},
  };
  for (const Case& c : cases) ExpectBadInput("run " + c.file + " --set " + c.set, c.message);
}

// Item 18: an unknown key under montecarlo.require is told the keys there.
TEST_F(Messages, AnUnknownRequirementKeyIsToldTheKeysThere) {
  const std::string mc = kProblems + "/robust/mc-report-eigop-stiffness20.yaml";
  const std::string keys = "(keys here: max_peak_torque_Nm, min_decay_rate_per_s, stable_fraction)";
  ExpectBadInput("run " + mc + " --set 'montecarlo.require={stable_fractio: 0.5}'",
                 "montecarlo.require.stable_fractio: unknown key; did you mean stable_fraction? " + keys);
  ExpectBadInput("run " + mc + " --set 'montecarlo.require={stable_fraction: 0.5, min_decay: 0.1}'",
                 "montecarlo.require.min_decay: unknown key " + keys);
}

}  // namespace
