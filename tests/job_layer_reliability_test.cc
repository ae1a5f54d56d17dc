// The job layer trusted with a results folder: the 23 findings of the
// second job-layer review (nothing lost, nothing invented), each through the
// real CLI as a user meets it. design/inputs.md lists every case with its
// exit code and message.

#include <fcntl.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "cli_test_support.h"
#include "core/run_control.h"

namespace {

namespace fs = std::filesystem;
const std::string kSource = ANTENNA_SOURCE_DIR;
const std::string kReport = kSource + "/problems/report-1992";

class Reliability : public antenna::testing::CliTest {
 protected:
  Reliability() : CliTest("antenna-reliability-") {}
  void TearDown() override {
    ::umount2((dir_ / "tmpfs").c_str(), MNT_DETACH);
    CliTest::TearDown();
  }
  // A fake gnuplot: an executable `gnuplot` in its own folder (for PATH).
  std::string FakeGnuplot(const std::string& script) {
    const fs::path bin = dir_ / "fakebin";
    fs::create_directories(bin);
    std::ofstream(bin / "gnuplot") << "#!/bin/sh\n" << script;
    fs::permissions(bin / "gnuplot", fs::perms::owner_all);
    return "env PATH=" + bin.string() + ":/usr/bin:/bin";
  }
  // Every entry of `dir` (names only, dot files included), sorted.
  static std::vector<std::string> Entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

// The CLI's test clock (src/cli/commands.cc): each reading of the job's clock
// moves it `step_s`, so --time-limit L is reached at reading ceil(L / step_s)
// on any machine (the job's wall_time_s stays real).
std::string TestClock(const std::string& step_s) { return "env ANTENNA_TEST_CLOCK_STEP_S=" + step_s; }

const char* kManeuver =
    "name: t/maneuver\nkind: maneuver\nvariant: report-1992\n"
    "maneuver:\n  profile: {type: bang_bang, torque_Nm: 30}\n  free_time_s: 10\n  output_points: 41\n";

// A slew whose x10-stiffness case cannot finish with 400 steps of dopri5
// between two outputs (its springs are ten times stiffer) while the nominal
// case can (measured: 300 stops the nominal case too, 1000 lets both finish).
const char* kSlewUnfinishedCase =
    "name: t/slew\nkind: slew\nvariant: report-1992\n"
    "integrator: {method: dopri5, max_steps: 400}\n"
    "slew:\n  profile: {type: bang_bang}\n  stiffness_scalings: [10]\n  horizon_s: 200\n  output_points: 201\n";

// 1. A full disk while the plots are drawn: the previous folder stays, exit 1.
TEST_F(Reliability, Item01DiskFullDuringPlotsKeepsThePreviousFolder) {
  const fs::path tmpfs = dir_ / "tmpfs";
  fs::create_directories(tmpfs);
  if (::geteuid() != 0 || ::mount("tmpfs", tmpfs.c_str(), "tmpfs", 0, "size=64k") != 0) {
    GTEST_SKIP() << "needs root to mount a 64 KiB tmpfs (the fake-gnuplot cases below run everywhere)";
  }
  const fs::path out = tmpfs / "out";
  ASSERT_EQ(Antenna("run " + Problem(kManeuver) + " --no-plots --quiet --out " + out.string()), 0) << Err();
  const std::vector<std::string> before = Entries(out);
  const std::string summary_before = Read(out / "summary.json");
  EXPECT_EQ(Antenna("run " + Problem(kManeuver) + " --plots --quiet --out " + out.string()), 1);
  EXPECT_EQ(Lines(Err()), 1) << Err();
  EXPECT_NE(Err().find("internal error"), std::string::npos) << Err();
  EXPECT_EQ(Entries(out), before);
  EXPECT_EQ(Read(out / "summary.json"), summary_before);
  // Nothing of the failed run is left on the small disk.
  for (const std::string& name : Entries(tmpfs)) EXPECT_EQ(name.find("staging"), std::string::npos) << name;
}

TEST_F(Reliability, Item01CutOffOrEmptyPlotFilesAreAFailureNotAResult) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Antenna("run " + Problem(kManeuver) + " --no-plots --quiet --out " + out.string()), 0) << Err();
  const std::string summary_before = Read(out / "summary.json");
  // gnuplot "succeeds" but leaves every file empty (what a full disk did).
  const std::string empty_files = FakeGnuplot(
      "while read -r line; do case \"$line\" in \"set output \"*) f=${line#set output }; f=${f#\\'}; f=${f%\\'}; "
      ": > \"$f\";; esac; done\nexit 0\n");
  EXPECT_EQ(Antenna("run " + Problem(kManeuver) + " --plots --quiet --out " + out.string(), empty_files), 1);
  EXPECT_NE(Err().find("did not write theta1.png whole (empty)"), std::string::npos) << Err();
  EXPECT_EQ(Lines(Err()), 1) << Err();
  EXPECT_EQ(Read(out / "summary.json"), summary_before);
  EXPECT_FALSE(fs::exists(out / "theta1.png"));
  // A PNG cut in the middle (no IEND chunk).
  const std::string cut = FakeGnuplot(
      "while read -r line; do case \"$line\" in \"set output \"*) f=${line#set output }; f=${f#\\'}; f=${f%\\'}; "
      "printf '\\211PNG\\r\\n\\032\\nxxxxxxxxxxxxxxxxxxxxxxxx' > \"$f\";; esac; done\nexit 0\n");
  EXPECT_EQ(Antenna("run " + Problem(kManeuver) + " --plots --quiet --out " + out.string(), cut), 1);
  EXPECT_NE(Err().find("no IEND chunk"), std::string::npos) << Err();
  EXPECT_EQ(Read(out / "summary.json"), summary_before);
  // The real gnuplot: whole files.
  EXPECT_EQ(Antenna("run " + Problem(kManeuver) + " --plots --quiet --out " + out.string()), 0) << Err();
  EXPECT_TRUE(fs::exists(out / "theta1.png"));
}

// 2. A folder with a summary.json but without the tool's marker is not ours.
TEST_F(Reliability, Item02AFolderIsOursOnlyWithTheMarker) {
  const fs::path mine = dir_ / "mine";
  fs::create_directories(mine / "src");
  std::ofstream(mine / "summary.json") << "{\"problem\": \"p\", \"kind\": \"modes\", \"file\": \"p.yaml\"}\n";
  std::ofstream(mine / "src" / "main.cc") << "int main() {}\n";
  std::ofstream(mine / "p.yaml") << "kind: modes\n";
  EXPECT_EQ(Antenna("run " + kReport + "/modes-free.yaml --out " + mine.string()), 2);
  EXPECT_NE(Err().find("holds something other than a job's output (no .antenna-output)"), std::string::npos) << Err();
  EXPECT_TRUE(fs::exists(mine / "src" / "main.cc"));
  EXPECT_TRUE(fs::exists(mine / "p.yaml"));
  // A job's own folder carries the marker and is replaced by the next run.
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Antenna("run " + kReport + "/modes-free.yaml --quiet --out " + out.string()), 0) << Err();
  EXPECT_TRUE(fs::is_regular_file(out / ".antenna-output"));
  ASSERT_EQ(Antenna("run " + kReport + "/modes-blocked.yaml --quiet --out " + out.string()), 0) << Err();
  EXPECT_EQ(Summary(out)["problem"], "report-1992/modes-blocked");
  // Even with the marker, a folder with a folder inside is not replaced.
  fs::create_directories(out / "notes");
  EXPECT_EQ(Antenna("run " + kReport + "/modes-free.yaml --quiet --out " + out.string()), 2);
  EXPECT_TRUE(fs::exists(out / "notes"));
}

// 3. A slew stiffness case that does not finish: exit 3 with its termination,
// no invented values.
TEST_F(Reliability, Item03UnfinishedSlewCaseIsAFailureWithoutInventedValues) {
  const fs::path out = dir_ / "out";
  EXPECT_EQ(Antenna("run " + Problem(kSlewUnfinishedCase) + " --quiet --out " + out.string()), 3) << Err();
  EXPECT_EQ(Lines(Err()), 1) << Err();
  const nlohmann::json s = Summary(out);
  EXPECT_FALSE(s["success"].get<bool>());
  EXPECT_EQ(s["termination"], "max_steps");
  ASSERT_EQ(s["stiffness_cases"].size(), 1u);
  const nlohmann::json& c = s["stiffness_cases"][0];
  EXPECT_FALSE(c["completed"].get<bool>());
  EXPECT_EQ(c["termination"], "max_steps");
  EXPECT_FALSE(c.contains("residual_vibration_energy_J")) << c.dump();
  EXPECT_FALSE(c.contains("peak_torque_Nm")) << c.dump();
  EXPECT_FALSE(c.contains("time_to_quiet_s")) << c.dump();
  // The nominal case finished: its values are there and real.
  EXPECT_GT(s["residual_vibration_energy_J"].get<double>(), 0.0);
  EXPECT_GT(s["peak_torque_Nm"].get<double>(), 0.0);
}

TEST_F(Reliability, Item03TimeLimitInASlewLeavesNoInventedValues) {
  const fs::path out = dir_ / "out";
  const std::string file = Problem(
      "name: t/slew\nkind: slew\nvariant: report-1992\n"
      "integrator: {rtol: 1e-12, atol: 1e-14}\n"
      "slew:\n  profile: {type: bang_bang}\n  stiffness_scalings: [0.8, 0.9, 1.1, 1.2, 1.3, 0.7, 1.4, 0.6]\n"
      "  horizon_s: 10000\n  output_points: 1001\n");
  // The limit at the 1000th reading of the clock (the integrator reads it
  // every 1024 right-hand sides): the nominal simulation is cut short after
  // the slew's end (its energy there is a value it reached), before the
  // horizon (no peak torque); no stiffness case finishes.
  EXPECT_EQ(Antenna("run " + file + " --time-limit 1 --quiet --out " + out.string(), TestClock("0.001")), 3) << Err();
  EXPECT_EQ(Lines(Err()), 1) << Err();
  EXPECT_NE(Err().find("slew job failed: the slew simulation ended with time_limit"), std::string::npos) << Err();
  const nlohmann::json s = Summary(out);
  EXPECT_EQ(s["termination"], "time_limit");
  EXPECT_FALSE(s.contains("peak_torque_Nm"));
  EXPECT_GT(s["residual_vibration_energy_J"].get<double>(), 0.0);
  ASSERT_EQ(s["stiffness_cases"].size(), 8u) << s.dump();
  for (const nlohmann::json& c : s["stiffness_cases"]) {
    EXPECT_FALSE(c["completed"].get<bool>()) << c.dump();
    EXPECT_FALSE(c.contains("residual_vibration_energy_J")) << c.dump();
  }
}

// 4. slew_design: a damping candidate's unfinished case fails the job; no
// other damping is chosen instead.
TEST_F(Reliability, Item04SlewDesignNeverChoosesAnotherDampingBecauseACaseFailed) {
  const fs::path out = dir_ / "out";
  const std::string file = Problem(
      "name: t/sd\nkind: slew_design\nvariant: report-1992\n"
      "slew:\n  stiffness_scalings: [10]\n  horizon_s: 300\n  output_points: 301\n"
      "design:\n  switches: 0\n  starts: 1\n  max_evaluations: 10\n  shaper: zvd\n  modes: [1]\n"
      "  integrator: {rtol: 1e-8, atol: 1e-10}\n"
      "  damping_candidates:\n"
      "    - {name: a, units: report, values: [-0.009071598235, 0.003599949397, 0.001999999924, -0.0002300754357, "
      "-0.06405947288, 0.01989164241, 0.002753537045, 0.001555425665]}\n"
      "    - {name: b, units: report, values: [-0.009071598235, 0.003599949397, 0.001999999924, -0.0002300754357, "
      "-0.06405947288, 0.01989164241, 0.002753537045, 0.001555425665]}\n"
      "integrator: {method: dopri5, max_steps: 400}\n");
  EXPECT_EQ(Antenna("run " + file + " --quiet --out " + out.string()), 3) << Err();
  const nlohmann::json s = Summary(out);
  EXPECT_EQ(s["termination"], "max_steps") << s.dump();
  EXPECT_FALSE(s["design"].contains("chosen_damping"));
  EXPECT_NE(Err().find("damping candidate a"), std::string::npos) << Err();
}

// 5. Nested output folders: a folder inside another job's folder, or inside
// one a running job is writing, is refused; a job whose target gained a
// folder while it ran does not delete it.
TEST_F(Reliability, Item05NestedOutputFoldersAreRefused) {
  const fs::path a = dir_ / "A";
  ASSERT_EQ(Antenna("run " + kReport + "/modes-free.yaml --quiet --out " + a.string()), 0) << Err();
  EXPECT_EQ(Antenna("run " + kReport + "/modes-free.yaml --quiet --out " + (a / "inner").string()), 2);
  EXPECT_NE(Err().find("lies inside the job output folder"), std::string::npos) << Err();
  EXPECT_FALSE(fs::exists(a / "inner"));
  // A running writer of B (its lock held) covers B's inside.
  const fs::path b = dir_ / "B";
  const int fd = ::open((dir_ / ".B.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  ASSERT_EQ(::write(fd, "4242\n", 5), 5);
  EXPECT_EQ(Antenna("run " + kReport + "/modes-free.yaml --quiet --out " + (b / "inner").string()), 2);
  EXPECT_NE(Err().find("which another antenna process (pid 4242) is writing"), std::string::npos) << Err();
  EXPECT_FALSE(fs::exists(b));
  ::close(fd);
}

TEST_F(Reliability, Item05AFolderPutIntoTheTargetWhileTheJobRunsSurvives) {
  const fs::path a = dir_ / "A";
  // The job stops in its plot step (its lock held, its staging folder
  // written) until the test says go: gnuplot waits on a FIFO, then is the
  // real one.
  const fs::path go = dir_ / "go";
  ASSERT_EQ(::mkfifo(go.c_str(), 0600), 0);
  const std::string waiting = FakeGnuplot("read -r line < '" + go.string() + "'\nexec /usr/bin/gnuplot \"$@\"\n");
  const std::string cmd = waiting + " " + std::string(ANTENNA_CLI) + " run " + Problem(kManeuver) +
                          " --plots --quiet --out " + a.string() + " 2> " + (dir_ / "stderr").string() +
                          "; echo $? > " + (dir_ / "rc").string();
  int late_reader = -1;  // a job that ended before its plots must not leave the test waiting
  std::thread job([&] {
    std::system(cmd.c_str());
    late_reader = ::open(go.c_str(), O_RDONLY | O_NONBLOCK);
  });
  const int writer = ::open(go.c_str(), O_WRONLY);  // returns once gnuplot waits
  ASSERT_GE(writer, 0);
  // Another "job" (or the user) creates A/inner while the job runs.
  fs::create_directories(a / "inner");
  std::ofstream(a / "inner" / "result.csv") << "precious\n";
  ASSERT_EQ(::write(writer, "go\n", 3), 3);
  ::close(writer);
  job.join();
  if (late_reader >= 0) ::close(late_reader);
  EXPECT_EQ(Read(dir_ / "rc"), "2\n") << Err();
  EXPECT_NE(Err().find("appeared while the job ran"), std::string::npos) << Err();
  EXPECT_EQ(Read(a / "inner" / "result.csv"), "precious\n");
}

// 6. Only the tool's own dead staging folders are removed.
TEST_F(Reliability, Item06AUserFolderWithTheStagingPrefixIsKept) {
  fs::create_directories(dir_ / ".x.staging-mine");
  std::ofstream(dir_ / ".x.staging-mine" / "notes.txt") << "mine\n";
  fs::create_directories(dir_ / ".x.staging-12");  // a live pid's name (init: never ours)
  std::ofstream(dir_ / ".x.staging-12" / "notes.txt") << "mine too\n";
  // A staging folder a killed run left: only the marker (naming x) and
  // files, dead pid.
  fs::create_directories(dir_ / ".x.staging-4194000");
  std::ofstream(dir_ / ".x.staging-4194000" / ".antenna-output") << "{\"output_folder\": \"x\"}\n";
  std::ofstream(dir_ / ".x.staging-4194000" / "summary.json") << "{}\n";
  ASSERT_EQ(Antenna("run " + kReport + "/modes-free.yaml --quiet --out " + (dir_ / "x").string()), 0) << Err();
  EXPECT_EQ(Read(dir_ / ".x.staging-mine" / "notes.txt"), "mine\n");
  EXPECT_EQ(Read(dir_ / ".x.staging-12" / "notes.txt"), "mine too\n");
  EXPECT_FALSE(fs::exists(dir_ / ".x.staging-4194000"));
}

// 7. merge never writes over one of its shards, nor over the single run.
TEST_F(Reliability, Item07MergeNeverOverwritesItsInputsOrTheSingleRun) {
  const std::string file = Problem(
      "name: t/mc\nkind: montecarlo\nvariant: consistent\n"
      "montecarlo:\n  gains: {units: report, values: [-0.02962710727, 0.02306327029, 0.002000000064, "
      "-0.002703838458, 0.01087222561, -0.01886248382, 0.002161643749, 0.002044325121]}\n"
      "uncertainty:\n  sampling: random\n  samples: 20\n  seed: 1\n"
      "  parameters: {mast: {base_stiffness_Nm_per_rad: {factor: [0.8, 1.2]}}}\n");
  const fs::path s0 = dir_ / "s0", s1 = dir_ / "s1";
  ASSERT_EQ(Antenna("run " + file + " --shard 0/2 --quiet --out " + s0.string()), 0) << Err();
  ASSERT_EQ(Antenna("run " + file + " --shard 1/2 --quiet --out " + s1.string()), 0) << Err();
  const std::string shard0 = Read(s0 / "summary.json");
  EXPECT_EQ(Antenna("merge " + s0.string() + " " + s1.string() + " --out " + s0.string()), 2);
  EXPECT_NE(Err().find("is one of the folders being read"), std::string::npos) << Err();
  EXPECT_EQ(Read(s0 / "summary.json"), shard0);
  // Without --out: results/<name>-merged, beside the single run's folder.
  ASSERT_EQ(Antenna("run " + file + " --quiet", "", dir_.string()), 0) << Err();
  const std::string single = Read(dir_ / "results" / "t" / "mc" / "summary.json");
  ASSERT_EQ(Antenna("merge " + s0.string() + " " + s1.string(), "", dir_.string()), 0) << Err();
  EXPECT_EQ(Read(dir_ / "results" / "t" / "mc" / "summary.json"), single);
  EXPECT_EQ(Summary(dir_ / "results" / "t" / "mc-merged")["execution"]["merged_shards"], 2);
}

// 8. --time-limit in every long step: the FE solve, the identification's
// starts, a hung gnuplot.
TEST_F(Reliability, Item08TimeLimitInFeModesAndIdentify) {
  const fs::path out = dir_ / "out";
  const std::string fe = Problem(
      "kind: fe_modes\nvariant: consistent\nfe_modes:\n  pitch_angle_deg: 90\n  mesh: {elements: 2000}\n"
      "  modes: 200\n  convergence_modes: 40\n");
  // The limit at the 5th reading of the job's clock: inside the Lanczos
  // steps (the solve reads it at each of its matrix products).
  EXPECT_EQ(Antenna("run " + fe + " --time-limit 0.05 --quiet --out " + out.string(), TestClock("0.01")), 3) << Err();
  EXPECT_EQ(Summary(out)["termination"], "time_limit");
  EXPECT_EQ(Lines(Err()), 1) << Err();
  // 10,000 starts (the bound); the limit at the 30th reading (each start
  // reads the clock twice: ~15 starts).
  std::string ratios, stiffnesses;
  for (int i = 0; i < 100; ++i) ratios += (i ? ", " : "") + std::to_string(0.5 + 0.05 * i);
  for (int i = 0; i < 10; ++i) stiffnesses += (i ? ", " : "") + std::to_string(2e5 * (1 + i));
  const std::string id = Problem("kind: identify\nidentify:\n  starts:\n    length_ratios: [" + ratios +
                                 "]\n    stiffnesses_Nm_per_rad: [" + stiffnesses + "]\n");
  EXPECT_EQ(Antenna("run " + id + " --time-limit 0.3 --quiet --out " + out.string(), TestClock("0.01")), 3) << Err();
  EXPECT_EQ(Summary(out)["termination"], "time_limit");
  EXPECT_EQ(Lines(Err()), 1) << Err();
}

TEST_F(Reliability, Item08AHungGnuplotIsKilledAtTheLimit) {
  const fs::path out = dir_ / "out";
  const std::string hung = FakeGnuplot("exec sleep 600\n");
  // The maneuver reads the job's clock fewer than 100 times (1e-6 s each):
  // the limit falls in the plots, gnuplot is killed after 0.5 s of waiting.
  EXPECT_EQ(Antenna("run " + Problem(kManeuver) + " --plots --quiet --time-limit 0.5 --out " + out.string(),
                    TestClock("1e-6") + " " + hung.substr(4)),
            3)
      << Err();
  const nlohmann::json s = Summary(out);
  EXPECT_EQ(s["termination"], "time_limit");
  EXPECT_EQ(s["failure"], "the time limit was reached while drawing the plots (none written)");
  EXPECT_EQ(s["integrator"]["termination"], "completed") << s.dump();  // the maneuver itself finished
  EXPECT_FALSE(fs::exists(out / "theta1.png"));
  EXPECT_TRUE(fs::exists(out / "maneuver.csv"));
}

// 9. slew_design stopped by the limit says time_limit, not infeasible.
TEST_F(Reliability, Item09SlewDesignTimeLimitIsItsTermination) {
  const fs::path out = dir_ / "out";
  // The limit at the 20th reading of the job's clock.
  EXPECT_EQ(Antenna("run " + kSource + "/problems/slew/report-switches3-eigop.yaml --time-limit 1 --quiet --no-plots "
                    "--out " + out.string(),
                    TestClock("0.05")),
            3)
      << Err();
  EXPECT_EQ(Summary(out)["termination"], "time_limit");
  EXPECT_EQ(Lines(Err()), 1) << Err();
}

// 10. A reader that went away does not kill the job.
TEST_F(Reliability, Item10ClosedStderrDoesNotKillTheJob) {
  const fs::path out = dir_ / "out";
  const std::string cmd = "bash -c '" + std::string(ANTENNA_CLI) + " run " + kReport + "/modes-free.yaml --out " +
                          out.string() + " 2>&1 | head -c1 > /dev/null; echo ${PIPESTATUS[0]} > " +
                          (dir_ / "rc").string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(Read(dir_ / "rc"), "0\n");
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

// 11. Malformed golden files and an unusable compare --out are bad input.
TEST_F(Reliability, Item11GoldenAndCompareBadInputIsExitTwo) {
  fs::create_directories(dir_ / "golden");
  std::ofstream(dir_ / "golden" / "a.json") << "{\"problem\": \"x\", \"gains_report_units\": [1, ";
  EXPECT_EQ(Antenna("golden --dir " + (dir_ / "golden").string()), 2) << Err();
  EXPECT_NE(Err().find("not valid JSON"), std::string::npos) << Err();
  EXPECT_EQ(Lines(Err()), 1);
  std::ofstream(dir_ / "golden" / "a.json") << "{\"problem\": \"x\", \"gains_report_units\": [NaN], "
                                               "\"gain_tolerance_rel\": 1e-6}";
  EXPECT_EQ(Antenna("golden --dir " + (dir_ / "golden").string()), 2) << Err();
  std::ofstream(dir_ / "afile") << "x";
  EXPECT_EQ(Antenna("compare " + kReport + " --out " + (dir_ / "afile" / "sub").string()), 2) << Err();
  EXPECT_NE(Err().find("is not a folder"), std::string::npos) << Err();
}

// 12. Bad input found while the job runs leaves nothing: no lock file, no
// parent folder.
TEST_F(Reliability, Item12RunTimeBadInputLeavesNothing) {
  const std::string file = Problem(
      "kind: response\nvariant: report-1992\nresponse:\n  initial_state: [0, 0, 0, 0, 0, 0, 0.01, 0]\n"
      "  gains: {units: report, values: [10.0001, 0, 0, 0, 0, 0, 0, 0]}\n");
  const fs::path out = dir_ / "new" / "deeper" / "out";
  EXPECT_EQ(Antenna("run " + file + " --out " + out.string()), 2) << Err();
  EXPECT_FALSE(fs::exists(dir_ / "new"));
  for (const std::string& name : Entries(dir_)) EXPECT_EQ(name.find(".lock"), std::string::npos) << name;
  // A successful run leaves no lock file either.
  ASSERT_EQ(Antenna("run " + kReport + "/modes-free.yaml --quiet --out " + (dir_ / "ok").string()), 0);
  for (const std::string& name : Entries(dir_)) EXPECT_EQ(name.find(".lock"), std::string::npos) << name;
}

// 13. Keys that would silently do nothing are errors.
TEST_F(Reliability, Item13EmptyCandidatesAndUselessRobustCorrection) {
  const std::string base = kSource + "/problems/slew/report-zvd-corrected-eigop.yaml";
  ExpectBadInput("run " + kSource + "/problems/slew/report-mixed-corrected-choose-damping.yaml "
                 "--set design.damping_candidates=[]",
                 "design.damping_candidates: an empty list");
  ExpectBadInput("run " + base + " --set design.robust_correction=true",
                 "design.robust_correction: has no effect without design.stiffness_scalings");
}

// 14. --set and the options: one document, a quoted scalar is a string, no
// unknown tags, no empty limits or shards.
TEST_F(Reliability, Item14OverridesAndOptionsMeanWhatTheySay) {
  const std::string modes = kReport + "/modes-free.yaml";
  ExpectBadInput("run " + modes + " --set \"$(printf 'modes.pitch_angle_deg=90\\n---\\n1')\"",
                 "the value holds a second YAML document");
  ExpectBadInput("run " + modes + " --set 'modes.pitch_angle_deg=\"90\"'", "found the quoted string \"90\"");
  ExpectBadInput("run " + Problem("kind: modes\nmodes: {pitch_angle_deg: '90'}\n"), "found the quoted string \"90\"");
  ExpectBadInput("run " + Problem("kind: modes\nplots: 'true'\n"), "plots: expected true or false");
  ExpectBadInput("run " + Problem("kind: modes\nmodes: {pitch_angle_deg: !custom 90}\n"), "the YAML tag !custom");
  ExpectBadInput("run " + modes + " --set 'modes.pitch_angle_deg=!custom 90'", "the YAML tag !custom");
  ExpectBadInput("run " + modes + " --time-limit 0", "--time-limit: '0' is not a number of seconds");
  ExpectBadInput("run " + modes + " --time-limit ''", "--time-limit: '' is not a number of seconds");
  ExpectBadInput("run " + modes + " --time-limit 1h", "--time-limit: '1h'");
  ExpectBadInput("run " + modes + " --shard ''", "--shard: empty");
}

// 15. An override's error names the override.
TEST_F(Reliability, Item15OverrideErrorsNameTheOverride) {
  ExpectBadInput("run " + kSource + "/problems/slew/report-zvd-corrected-eigop.yaml --set design.modes=[5]",
                 "--set design.modes=[5]: design.modes:");
  ExpectBadInput("run " + kReport + "/modes-free.yaml --set foo.bar=1", "--set foo.bar=1: foo: unknown key");
}

// 16. Unknown keys: the nearest allowed key, and the allowed ones.
TEST_F(Reliability, Item16UnknownKeysSuggestTheNearest) {
  ExpectBadInput("run " + Problem("kind: modes\nmodel:\n  mast: {base_stifness_Nm_per_rad: 1e6}\n"),
                 "model.mast.base_stifness_Nm_per_rad: unknown key; did you mean base_stiffness_Nm_per_rad? (keys "
                 "here: ");
  ExpectBadInput("run " + Problem("kind: modes\nmodes: {colour: red}\n"), "modes.colour: unknown key (keys here: ");
}

// 17. A bound's message shows the value that failed.
TEST_F(Reliability, Item17BoundMessagesShowTheValue) {
  ExpectBadInput("run " + Problem("kind: response\nvariant: report-1992\nresponse:\n  initial_state: [0, 0, 0, 0, 0, 0, "
                                  "0.01, 0]\n  gains: {units: report, values: [10.0001, 0, 0, 0, 0, 0, 0, 0]}\n"),
                 "a gain is 10.0001 in report units");
  ExpectBadInput("run " + Problem(std::string(kManeuver) + "  \n") + " --set maneuver.free_time_s=100001",
                 "maneuver.free_time_s: must be in [0, 1e5] s (found 100001)");
}

// 18. A lock holder that has not written its pid yet: "pid unknown".
TEST_F(Reliability, Item18UnknownHolderSaysSo) {
  const int fd = ::open((dir_ / ".out.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  ExpectBadInput("run " + kReport + "/modes-free.yaml", "another antenna process (pid unknown) is writing");
  ::close(fd);
}

// 19. reproduce and golden outside tolerance: one stderr line.
TEST_F(Reliability, Item19OutsideToleranceSaysWhichOnStderr) {
  fs::create_directories(dir_ / "problems");
  std::string text = Read(kReport + "/modes-free.yaml");
  const size_t published = text.find("published:");
  ASSERT_NE(published, std::string::npos);
  text = text.substr(0, published) +
         "published:\n  - {quantity: \"a wrong row\", path: /modes/0/natural_frequency_rad_s, printed: \"123.456\"}\n";
  std::ofstream(dir_ / "problems" / "modes-free.yaml") << text;
  EXPECT_EQ(Antenna("reproduce --problems " + (dir_ / "problems").string()), 3) << Err();
  EXPECT_EQ(Lines(Err()), 1) << Err();
  EXPECT_NE(Err().find("a wrong row"), std::string::npos) << Err();
  fs::create_directories(dir_ / "golden");
  nlohmann::json g = nlohmann::json::parse(Read(kSource + "/tests/golden/report-1992--printed-gain-vector.json"));
  g["gains_report_units"][0] = g["gains_report_units"][0].get<double>() * 1.5;
  std::ofstream(dir_ / "golden" / "changed.json") << g.dump(2);
  EXPECT_EQ(Antenna("golden --dir " + (dir_ / "golden").string()), 3) << Err();
  EXPECT_EQ(Lines(Err()), 1) << Err();
  EXPECT_NE(Err().find("changed.json"), std::string::npos) << Err();
}

// 20. Solver logging goes through the tool's own quiet policy.
TEST_F(Reliability, Item20IdentifyIsQuietWithQuiet) {
  const fs::path out = dir_ / "out";
  const std::string id = Problem(
      "kind: identify\nidentify:\n  starts:\n    length_ratios: [0.001, 0.01, 0.1, 1, 10, 100, 1000]\n"
      "    stiffnesses_Nm_per_rad: [1, 1e3, 1e6, 1e9, 1e12]\n");
  // 175 starts, some of which the solver cannot take anywhere (stiffness
  // 1e12 and 1 N m/rad): the job converges (2 distinct roots) and says
  // nothing, Ceres's logging (ResidualBlock ...) included.
  EXPECT_EQ(Antenna("run " + id + " --quiet --out " + out.string()), 0) << Err();
  EXPECT_EQ(Err(), "");
  EXPECT_EQ(Out(), "");
  const nlohmann::json s = Summary(out);
  EXPECT_EQ(s["termination"], "converged");
  EXPECT_EQ(s["identification"]["starts"], 175);
}

// 21. Errors that would blame a default name the key to add.
TEST_F(Reliability, Item21ErrorsOnDefaultsNameTheKeyToAdd) {
  ExpectBadInput("run " + Problem("kind: fe_modes\nvariant: consistent\nfe_modes:\n  modes: 6\n  controllers:\n"
                                  "    - {name: a, designed_on: consistent, units: report, values: [0, 0, 0.002, 0, 0, "
                                  "0, 0.002, 0]}\n  response: {enabled: true}\n"),
                 "fe_modes.response.modes is not in the file: its default fails; add the key");
}

// 22. The progress line is the job's, not one start's.
TEST(ReliabilityProgress, Item22AJobProgressHidesTheInnerStepsCounts) {
  // A clock that moves only when the test moves it.
  using Clock = antenna::RunControl::Clock;
  Clock::time_point now{};
  antenna::RunControl control([&now] { return now; });
  std::vector<std::string> lines;
  control.set_progress([&](const std::string& line) { lines.push_back(line); }, 0.0);
  now += std::chrono::seconds(1);  // lines are at most one a second
  {
    antenna::RunControl::Progress job(&control, "design starts", 4, "starts");
    now += std::chrono::seconds(2);
    control.Report("optimizing (LD_SLSQP)", 1, 3000, "evaluations", now);
    job.Advance();
  }
  ASSERT_EQ(lines.size(), 1u);
  // A quarter in 2 s: 6 s left.
  EXPECT_EQ(lines[0], "design starts: 1 / 4 starts (25 %), about 6 s left");
  // Without one, the inner step reports, once a second at most.
  now += std::chrono::milliseconds(999);
  control.Report("integrating", 1, 2, "s", now);
  EXPECT_EQ(lines.size(), 1u);
  now += std::chrono::milliseconds(1);
  control.Report("integrating", 1, 4, "s", now - std::chrono::seconds(3));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1], "integrating: 1 / 4 s (25 %), about 9 s left");
}

// 23. A flow list nested 10,000 deep: "nested more than 64 levels".
TEST_F(Reliability, Item23DeepNestingIsNamed) {
  ExpectBadInput("run " + Problem("kind: modes\nmodes: {pitch_angle_deg: " + std::string(10000, '[') +
                                  std::string(10000, ']') + "}\n"),
                 "nested more than 64 levels deep");
}

// Also expected: montecarlo.require, the stability floor, the resolved inputs.
// A Monte Carlo of collocated rate feedback (every member stable, the
// slowest decay small but positive) over +-20 % base stiffness.
std::string CollocatedMonteCarlo(const std::string& montecarlo_extra, int samples) {
  return "name: t/mc\nkind: montecarlo\nvariant: consistent\n"
         "montecarlo:\n  gains: {units: report, values: [0, 0, 0.002, 0, 0, 0, 0.002, 0]}\n" +
         montecarlo_extra + "uncertainty:\n  sampling: random\n  samples: " + std::to_string(samples) +
         "\n  seed: 1\n  parameters: {mast: {base_stiffness_Nm_per_rad: {factor: [0.8, 1.2]}}}\n";
}

TEST_F(Reliability, MonteCarloRequirementMissedIsAFailure) {
  const fs::path out = dir_ / "mc";
  const std::string file = Problem(CollocatedMonteCarlo("  require: {stable_fraction: 0.999}\n", 20));
  // Every member's slowest decay is in [0.0247, 0.0254] 1/s: all 20 stable
  // above the default floor (1e-6 1/s), the requirement met.
  EXPECT_EQ(Antenna("run " + file + " --quiet --out " + out.string()), 0) << Err();
  EXPECT_EQ(Err(), "");
  nlohmann::json s = Summary(out);
  EXPECT_TRUE(s["require"]["met"].get<bool>()) << s.dump();
  EXPECT_EQ(s["require"]["stable_fraction"]["achieved"].get<double>(), 1.0);
  EXPECT_EQ(s["termination"], "completed");
  // A floor of 0.025 1/s: 11 of the 20 members stable, the requirement missed.
  EXPECT_EQ(Antenna("run " + file + " --quiet --set montecarlo.stability_floor_per_s=0.025 --out " + out.string()), 3);
  EXPECT_EQ(Lines(Err()), 1) << Err();
  EXPECT_NE(Err().find("the requirement is not met: stable fraction 0.55 < 0.999 (11 of 20 members stable)"),
            std::string::npos)
      << Err();
  s = Summary(out);
  EXPECT_EQ(s["termination"], "requirement_not_met");
  EXPECT_FALSE(s["require"]["met"].get<bool>());
  EXPECT_EQ(s["stable"], 11);
  // A requirement no member can miss, and one every member misses.
  EXPECT_EQ(Antenna("run " + file + " --quiet --set montecarlo.require.stable_fraction=1e-9 --out " + out.string()), 0)
      << Err();
  EXPECT_EQ(Antenna("run " + file + " --quiet --set 'montecarlo.require={min_decay_rate_per_s: 10}' --out " +
                    out.string()),
            3);
  EXPECT_NE(Err().find("the requirement is not met: slowest decay 0.0246559 1/s < 10 1/s"), std::string::npos)
      << Err();
  EXPECT_EQ(Summary(out)["termination"], "requirement_not_met");
  ExpectBadInput("run " + file + " --set montecarlo.require.max_peak_torque_Nm=30",
                 "max_peak_torque_Nm: needs montecarlo.simulation");
}

TEST_F(Reliability, MonteCarloStabilityFloorMakesMarginalMembersUnstable) {
  const fs::path out = dir_ / "out";
  const std::string file = Problem(CollocatedMonteCarlo("", 10));
  ASSERT_EQ(Antenna("run " + file + " --quiet --out " + out.string()), 0) << Err();
  const nlohmann::json s = Summary(out);
  EXPECT_EQ(s["stability_floor_per_s"].get<double>(), 1e-6);
  const double slowest = s["slowest_decay_rate_per_s"]["min"].get<double>();
  const int stable = s["stable"].get<int>();
  // A floor above the slowest member's decay makes that member not stable.
  ASSERT_EQ(Antenna("run " + file + " --quiet --set montecarlo.stability_floor_per_s=" +
                    std::to_string(std::min(1.0, std::max(0.0, slowest) * 1.01 + 1e-12)) + " --out " + out.string()),
            0)
      << Err();
  EXPECT_LT(Summary(out)["stable"].get<int>(), std::max(stable, 1));
}

TEST_F(Reliability, SummaryRecordsTheResolvedInputs) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Antenna("run " + kReport + "/eigop-10pct.yaml --quiet --set model.antenna.dish_mass_kg=400 --out " +
                    out.string()),
            0)
      << Err();
  const nlohmann::json s = Summary(out);
  EXPECT_EQ(s["resolved_model"]["antenna"]["dish_mass_kg"].get<double>(), 400.0);
  EXPECT_EQ(s["resolved_model"]["mast"]["base_stiffness_Nm_per_rad"].get<double>(), 1.867e6);  // a default
  EXPECT_EQ(s["resolved_model"]["variant"], "report-1992");
  EXPECT_EQ(s["tool"]["version"].get<std::string>().empty(), false);
  EXPECT_TRUE(s["tool"].contains("build_type"));
  EXPECT_EQ(s["post_maneuver_state"].size(), 8u);
  EXPECT_EQ(s["gains"]["report_units"].size(), 8u);
  EXPECT_EQ(s["gains"]["si"].size(), 8u);
}

}  // namespace
