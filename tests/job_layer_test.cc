// The job layer as a user meets it: exit codes, whole outputs, bounded and
// strict inputs (design/inputs.md lists every case). Each test reproduces
// one finding of the job-layer review through the real CLI.

#include <sys/file.h>
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "cli_test_support.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

namespace fs = std::filesystem;
const std::string kSource = ANTENNA_SOURCE_DIR;
const std::string kReport = kSource + "/problems/report-1992";

class JobLayer : public antenna::testing::CliTest {
 protected:
  JobLayer() : CliTest("antenna-job-layer-") {}
};

const char* kManeuver =
    "name: t/maneuver\nkind: maneuver\nvariant: report-1992\n"
    "maneuver:\n  profile: {type: bang_bang, torque_Nm: 30}\n  free_time_s: 10\n  output_points: 41\n";

TEST_F(JobLayer, DuplicateKeysAreErrorsNamingBothLines) {
  ExpectBadInput("run " + Problem("kind: modes\nmodel:\n  gimbal: {stiffness_Nm_per_rad: 5, stiffness_Nm_per_rad: 0}\n"),
                 ":3: model.gimbal.stiffness_Nm_per_rad: duplicate key (first at line 3)");
  ExpectBadInput("run " + Problem("kind: modes\nmodel:\n  gimbal: {stiffness_Nm_per_rad: 5}\nmodel: {}\n"),
                 ":4: model: duplicate key (first at line 2)");
}

TEST_F(JobLayer, FailedIntegrationExitsThreeWithoutInventedValues) {
  const fs::path out = dir_ / "out";
  const std::string file = Problem(std::string(kManeuver) + "integrator: {max_steps: 1}\n");
  EXPECT_EQ(Antenna("run " + file + " --out " + out.string()), 3) << Err();
  EXPECT_EQ(Out().find("done"), std::string::npos);
  const std::string err = Err();
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("failed: the maneuver simulation ended with max_steps"), std::string::npos) << err;
  const nlohmann::json s = Summary(out);
  EXPECT_FALSE(s["success"].get<bool>());
  EXPECT_EQ(s["termination"], "max_steps");
  EXPECT_FALSE(s.contains("state_at") && s["state_at"].contains("tau2"));
  EXPECT_FALSE(s["energy"].contains("relative_drift_after_maneuver"));
}

TEST_F(JobLayer, BlowUpIsDivergedNotSettled) {
  // The report's EIGOP gains on the consistent model: Re lambda = +1.36 1/s.
  const fs::path out = dir_ / "out";
  const std::string file = Problem(
      "kind: response\nvariant: consistent\nresponse:\n  horizon_s: 2000\n  output_points: 2001\n"
      "  initial_state: [2.053e-4, 4.311e-4, -1.7963e-3, 9.252e-4, -6.438e-6, -1.157e-4, -6.173e-3, 9.496e-3]\n"
      "  gains: {units: report, values: [-9.0716e-3, 3.6e-3, 2.0e-3, -2.3008e-4, -6.406e-2, 1.9892e-2, 2.7535e-3, "
      "1.5554e-3]}\n");
  EXPECT_EQ(Antenna("run " + file + " --out " + out.string()), 3) << Err();
  const nlohmann::json s = Summary(out);
  EXPECT_EQ(s["termination"], "diverged");
  EXPECT_FALSE(s["settled"].get<bool>());
  const std::string csv = Read(out / "response.csv");
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_EQ(csv.find("inf"), std::string::npos);
  EXPECT_EQ(Read(out / "summary.json").find("null"), std::string::npos);
}

TEST_F(JobLayer, SolverThatDidNoWorkIsNotASuccess) {
  const fs::path out = dir_ / "out";
  EXPECT_EQ(Antenna("run " + kReport + "/max-decay-30Nm.yaml --no-plots --set design.max_evaluations=1 --out " +
                    out.string()),
            3)
      << Err();
  const nlohmann::json s = Summary(out);
  EXPECT_FALSE(s["success"].get<bool>());
  EXPECT_EQ(s["termination"], "budget_exhausted");
  ASSERT_TRUE(s.contains("overrides"));
  EXPECT_EQ(s["overrides"][0], "design.max_evaluations=1");
}

TEST_F(JobLayer, HorizonsAndCountsHaveBounds) {
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.horizon_s=1e12",
                 "design.horizon_s: must be in (0, 1e4] s (found 1e12)");
  ExpectBadInput("run " + Problem(std::string(kManeuver) + "integrator: {max_steps: 1e12}\n"),
                 ":8: integrator.max_steps: the number 1e12 is out of range");
  ExpectBadInput("run " + Problem(std::string(kManeuver) + "integrator: {max_steps: 20000000}\n"),
                 "integrator.max_steps: must be between 1 and 1e7 (found 20000000)");
  ExpectBadInput("run " + kReport + "/pitch-maneuver.yaml --set maneuver.output_points=1000000000",
                 "maneuver.output_points: must be between 2 and 1e5 (found 1000000000)");
  ExpectBadInput("run " + kReport + "/eigop-10pct.yaml --set design.homotopy_steps=1000000",
                 "design.homotopy_steps: must be between 1 and 1000");
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.samples=10000000",
                 "design.samples: must be between 3 and 20001");
  ExpectBadInput("run " + kReport + "/eigop-10pct.yaml --set verification.horizon_s=1e9",
                 "verification.horizon_s: must be in [0.01, 1e5] s");
}

TEST_F(JobLayer, DesignEngineKeysHaveBounds) {
  struct Case {
    const char* problem;
    const char* set;
    const char* message;
  };
  const Case cases[] = {
      {"max-decay-30Nm", "design.starts=0", "design.starts: must be between 1 and 256"},
      {"max-decay-30Nm", "design.threads=100", "design.threads: must be between 0 (all cores) and 64"},
      {"max-decay-30Nm", "design.max_peaks=0", "design.max_peaks: must be between 1 and 1000"},
      {"max-decay-30Nm", "design.torque_constraint=dense",
       "design.torque_constraint: 'dense' is not one of: local_reduction, sampled, aggregated"},
      {"eigop-10pct", "design.starts=4", "design.starts: not used by method eigop"},
      {"max-decay-30Nm", "design.max_restarts=11", "design.max_restarts: must be between 0 and 10"},
      {"min-peak-torque-10pct", "design.min_decay_rate_per_s=-1", "design.min_decay_rate_per_s: must be in [0, 10] 1/s"},
      {"max-decay-30Nm", "design.min_decay_rate_per_s=0.1", "design.min_decay_rate_per_s: not used by method max_decay"},
      {"max-decay-30Nm", "design.aggregation_rho=0.5", "design.aggregation_rho: must be in [1, 1e6]"},
      {"max-decay-30Nm", "design.measurement_filter_rad_s=-1",
       "design.measurement_filter_rad_s: must be 0 (none) or in (0, 1e4] rad/s"},
      {"eigop-10pct", "design.measurement_filter_rad_s=20", "design.measurement_filter_rad_s: not used by method eigop"},
      {"max-decay-30Nm", "design.seed=-1", "design.seed: a seed must be a whole number in [0, 2^31 - 1], found -1"},
  };
  for (const Case& c : cases) {
    ExpectBadInput("run " + kReport + "/" + c.problem + ".yaml --set " + c.set, c.message);
  }
}

// The roll-off problem reaches the job as a controller with states: the
// summary's controller has its 2 filter states, the closed loop 10
// eigenvalues, the gains say they are not a state feedback, and the
// resolved options carry the corner.
TEST_F(JobLayer, TheRollOffProblemIsAControllerWithStates) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Antenna("run " + kSource + "/problems/consistent/max-decay-collocated-rolloff-30Nm.yaml --no-plots --quiet "
                    "--set design.starts=2 --out " + out.string()),
            0)
      << Err();
  const nlohmann::json s = Summary(out);
  EXPECT_EQ(s["controller"]["states"].size(), 2u) << s["controller"].dump();
  EXPECT_EQ(s["closed_loop"]["eigenvalues"].size(), 10u);
  EXPECT_TRUE(s["gains"].contains("meaning"));
  EXPECT_EQ(s["resolved_options"]["design"]["measurement_filter_rad_s"], 20.0);
  EXPECT_TRUE(s["success"].get<bool>());
}

TEST_F(JobLayer, LargeProblemFileIsRejectedBeforeParsing) {
  ExpectBadInput("run " + Problem("kind: modes\ndescription: '" + std::string(2 << 20, 'x') + "'\n"),
                 "larger than 1048576 bytes");
}

TEST_F(JobLayer, SiGainsLabelledReportAreRejectedAtTheirLine) {
  ExpectBadInput("run " + Problem("kind: response\nresponse:\n  initial_state: [0, 0, 0, 0, 0, 0, 0.01, 0]\n"
                                  "  gains:\n    units: report\n    values: [-3.2e4, 1.3e4, 7.1e3, -820, -2.3e5, "
                                  "7.1e4, 9.8e3, 5.5e3]\n"),
                 ":6: response.gains.values: a gain is 230000 in report units, above the bound 10");
}

TEST_F(JobLayer, RunTimeInputErrorsNameTheirOwnKey) {
  ExpectBadInput("run " + kReport + "/eigop-10pct.yaml --set design.modes=[]",
                 "eigop-10pct.yaml: --set design.modes=[]: design.modes: at least one mode needs a target");
  ExpectBadInput("run " + Problem("kind: modes\nmodel:\n  antenna: {dish_mass_kg: 1.0e-300}\n"),
                 ":3: model.antenna.dish_mass_kg: must be in [0.01, 1e+07] kg, got 1e-300");
}

TEST_F(JobLayer, FilesFoldersAndEncodingsAreBadInput) {
  ExpectBadInput("run " + dir_.string(), "is a directory, expected a problem file");
  ExpectBadInput("run " + Problem("name: caf\xe9\nkind: modes\n"), ":1: the file holds a byte that is not UTF-8 (0xE9)");
  ExpectBadInput("run " + Problem(std::string("name: a\0b\nkind: modes\n", 23)), ":1: the file holds a NUL byte");
  EXPECT_EQ(Antenna("compare " + (dir_ / "missing").string()), 2);
  EXPECT_NE(Err().find("no such directory"), std::string::npos);
  fs::create_directories(dir_ / "empty");
  EXPECT_EQ(Antenna("compare " + (dir_ / "empty").string()), 2);
  EXPECT_NE(Err().find("no .yaml problem files"), std::string::npos);
  EXPECT_EQ(Antenna("golden --dir " + (dir_ / "missing").string()), 2);
  EXPECT_EQ(Antenna("golden --dir " + (dir_ / "empty").string()), 2);
  EXPECT_EQ(Antenna("reproduce --problems " + (dir_ / "empty").string()), 2);
}

TEST_F(JobLayer, AcceptedButWrongInputsAreNowErrors) {
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.homotopy_steps=20",
                 "design.homotopy_steps: not used by method max_decay (a key of: eigop)");
  // An added block's key without the block, the block twice or one the
  // objective has: errors at the key, never silently applied or ignored.
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.max_natural_frequency_rad_s=11",
                 "design.max_natural_frequency_rad_s: not used by method max_decay (a key of the bandwidth "
                 "constraint block: add it with design.constraints: [bandwidth])");
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.constraints=[bandwidth,bandwidth] "
                 "--set design.max_natural_frequency_rad_s=11",
                 "design.constraints: bandwidth is listed twice");
  ExpectBadInput("run " + kReport + "/min-peak-torque-10pct.yaml --set design.constraints=[damping]",
                 "design.constraints: damping is already a block of min_peak_torque");
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.constraints=[bandwidth]",
                 "design.max_natural_frequency_rad_s: must be in (0, 1e4] rad/s with the bandwidth block");
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.constraints=[margins]", "design.constraints");
  // The controller structure's keys: at the key, never silently dropped.
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.measured_states=[th1_rad]",
                 "design.measured_states: a key of controller structure measured_states (set design.controller: "
                 "measured_states)");
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.controller=measured_states",
                 "design.measured_states: 1 to 8 of the design states are needed");
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.controller=measured_states "
                 "--set design.measured_states=[th1_rad,th1_rad]",
                 "design.measured_states: th1_rad is listed twice");
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.controller=measured_states "
                 "--set design.measured_states=[th5_rad]",
                 "design.measured_states: 'th5_rad' is not one of");
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.controller=output_feedback",
                 "design.controller: 'output_feedback' is not one of");
  ExpectBadInput("run " + kReport + "/eigop-10pct.yaml --set design.controller=measured_states",
                 "design.controller: not used by method eigop");
  ExpectBadInput("run " + kReport + "/eigop-10pct.yaml --set design.max_natural_frequency_rad_s=11",
                 "design.max_natural_frequency_rad_s: not used by method eigop (a key of the bandwidth constraint "
                 "block of the optimization methods)");
  // A given start on a state the structure does not measure.
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.controller=measured_states "
                 "--set design.measured_states=[th1_rad,th1_rate_rad_s] --set design.initial_gains=[1,1,0,0,1,0,0,0]",
                 "design.initial_gains: g2 must be 0: th2_rad is not measured by controller measured_states");
  // The bounds of the polish and of the smoothing, at the key (the
  // comparison's own numbers), on both sides of each bound.
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.polish_steps=-1",
                 "design.polish_steps: must be between 0 and 1000");
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.polish_steps=1001",
                 "design.polish_steps: must be between 0 and 1000");
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.method=max_smoothed_decay "
                 "--set design.smoothing_epsilon_per_s=0",
                 "design.smoothing_epsilon_per_s: must be in (0, 1] 1/s");
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.method=max_smoothed_decay "
                 "--set design.smoothing_epsilon_per_s=1.5",
                 "design.smoothing_epsilon_per_s: must be in (0, 1] 1/s");
  ExpectBadInput("run " + kReport + "/max-decay-30Nm.yaml --set design.smoothing_epsilon_per_s=1e-4",
                 "design.smoothing_epsilon_per_s: not used by method max_decay");
  ExpectBadInput("run " + kReport + "/eigop-10pct.yaml --set design.modes=[1,1,2,3]",
                 "design.modes: mode 1 is listed twice");
  ExpectBadInput("run " + Problem("kind: response\n"), "response: missing required key");
  ExpectBadInput("run " + Problem("kind: modes\n---\nkind: maneuver\n"), "a second YAML document");
  ExpectBadInput("run " + Problem("kind: maneuver\nmaneuver:\n  profile: {type: bang_coast_bang, switch_on_s: 90}\n"),
                 ":3: maneuver.profile.switch_off_s: missing required key");
  ExpectBadInput("run " + Problem("name: \"a'b\"\nkind: modes\n"), ":1: name: expected a relative name");
}

TEST_F(JobLayer, CommandLine) {
  EXPECT_EQ(Antenna("frobnicate"), 2);
  EXPECT_NE(Err().find("unknown command 'frobnicate'"), std::string::npos) << Err();
  EXPECT_EQ(Antenna("--version"), 0);
  EXPECT_NE(Out().find("antenna 0."), std::string::npos) << Out();
  EXPECT_EQ(Antenna("--help"), 0);
  EXPECT_NE(Out().find("3  the job ran and its result is a failure"), std::string::npos);
  EXPECT_EQ(Antenna("run " + kReport + "/modes-free.yaml --out ''"), 2);
  EXPECT_NE(Err().find("--out: the output folder must not be empty"), std::string::npos) << Err();
  // Raw bytes are never echoed.
  ExpectBadInput("run " + kReport + "/modes-free.yaml --set 'modes.pitch_angle_deg=\x01\x02'",
                 "holds a control character (0x01)");
}

TEST_F(JobLayer, OverridesAreValidatedLikeTheFile) {
  const fs::path out = dir_ / "good";
  EXPECT_EQ(Antenna("run " + kReport + "/modes-free.yaml --set modes.pitch_angle_deg=45 --out " + out.string()), 0);
  const nlohmann::json s = Summary(out);
  EXPECT_NEAR(s["pitch_angle_rad"].get<double>(), 0.7853981633974483, 1e-15);
  EXPECT_EQ(s["overrides"][0], "modes.pitch_angle_deg=45");
  ExpectBadInput("run " + kReport + "/modes-free.yaml --set modes.pitch_angle_deg=steep",
                 "--set modes.pitch_angle_deg=steep: modes.pitch_angle_deg: expected a finite number, found 'steep'");
  ExpectBadInput("run " + kReport + "/modes-free.yaml --set modes.colour=red", "modes.colour: unknown key");
}

TEST_F(JobLayer, AReusedOutputFolderIsReplacedWhole) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Antenna("run " + kReport + "/modes-free.yaml --out " + out.string()), 0);
  std::ofstream(out / "stale.csv") << "from an earlier job\n";
  ASSERT_EQ(Antenna("run " + kReport + "/modes-blocked.yaml --out " + out.string()), 0);
  EXPECT_FALSE(fs::exists(out / "stale.csv"));
  EXPECT_EQ(Summary(out)["problem"], "report-1992/modes-blocked");
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string().find("staging"), std::string::npos) << e.path();
  }
  // A folder that is not a job's output is never replaced.
  fs::create_directories(dir_ / "mine");
  std::ofstream(dir_ / "mine" / "thesis.tex") << "x";
  EXPECT_EQ(Antenna("run " + kReport + "/modes-free.yaml --out " + (dir_ / "mine").string()), 2);
  EXPECT_TRUE(fs::exists(dir_ / "mine" / "thesis.tex"));
}

TEST_F(JobLayer, ASecondWriterGetsAClearError) {
  const fs::path out = dir_ / "out";
  const int fd = ::open((dir_ / ".out.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  ASSERT_EQ(::write(fd, "4242\n", 5), 5);
  EXPECT_EQ(Antenna("run " + kReport + "/modes-free.yaml --out " + out.string()), 2);
  EXPECT_NE(Err().find("another antenna process (pid 4242) is writing this folder"), std::string::npos) << Err();
  EXPECT_FALSE(fs::exists(out));
  ::close(fd);
  EXPECT_EQ(Antenna("run " + kReport + "/modes-free.yaml --out " + out.string()), 0);
}

TEST_F(JobLayer, PlotFailureLeavesThePreviousFolder) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Antenna("run " + Problem(kManeuver) + " --no-plots --out " + out.string()), 0);
  // No gnuplot on PATH: an internal error (1), and the old folder stays.
  EXPECT_EQ(Antenna("run " + Problem(kManeuver) + " --plots --out " + out.string(), "env PATH=/nonexistent"), 1);
  EXPECT_NE(Err().find("cannot start gnuplot"), std::string::npos) << Err();
  EXPECT_EQ(Out(), "");
  EXPECT_TRUE(fs::exists(out / "maneuver.csv"));
  EXPECT_FALSE(fs::exists(out / "theta1.png"));
}

TEST_F(JobLayer, ApostrophesInTheOutputPathAreSafeForPlots) {
  const fs::path out = dir_ / "it's here";
  EXPECT_EQ(Antenna("run " + Problem(kManeuver) + " --plots --out \"" + out.string() + "\""), 0) << Err();
  EXPECT_TRUE(fs::exists(out / "theta1.png"));
  EXPECT_TRUE(fs::exists(out / "mast_moments.svg"));
}

TEST_F(JobLayer, TimeLimitEndsTheJobWithItsTermination) {
  const fs::path out = dir_ / "out";
  const std::string file = Problem(
      "kind: maneuver\nvariant: consistent\nmaneuver:\n  profile: {type: bang_bang}\n  free_time_s: 5000\n"
      "  output_points: 101\n");
  // The CLI's test clock (src/cli/commands.cc) moves 0.01 s at each reading:
  // the limit is reached at the 20th, whatever the machine's speed.
  EXPECT_EQ(Antenna("run " + file + " --time-limit 0.2 --quiet --out " + out.string(),
                    "env ANTENNA_TEST_CLOCK_STEP_S=0.01"),
            3)
      << Err();
  EXPECT_EQ(Summary(out)["termination"], "time_limit");
  EXPECT_NE(Err().find("time_limit"), std::string::npos) << Err();
}

}  // namespace
