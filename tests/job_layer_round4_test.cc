// The job layer's fourth review (nothing lost, nothing invented): the lock
// file and the staging folders recognised for what they are, signals and a
// full disk that leave no lock and no parent folder, a claim that another
// claim's probe cannot refuse, symbolic links in --out, a design whose loop
// is not stable, and the values of a run cut short. Each through the real
// CLI as a user meets it; design/inputs.md lists the cases with their exit
// codes and messages.

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "cli_test_support.h"

namespace {

namespace fs = std::filesystem;
const std::string kSource = ANTENNA_SOURCE_DIR;
const std::string kModes = kSource + "/problems/report-1992/modes-free.yaml";
const std::string kRollOff = kSource + "/problems/consistent/max-decay-collocated-rolloff-30Nm.yaml";
const std::string kMaxDamping = kSource + "/problems/consistent/max-damping-30Nm.yaml";

// A maneuver long enough (3,000 s of free motion) that a signal finds it running.
const char* kLongManeuver =
    "name: t/long\nkind: maneuver\nvariant: consistent\nmaneuver:\n  profile: {type: bang_bang}\n"
    "  free_time_s: 3000\n  output_points: 101\n";

class Round4 : public antenna::testing::CliTest {
 protected:
  Round4() : CliTest("round4-") {}
  void TearDown() override {
    ::umount2((dir_ / "tmpfs").c_str(), MNT_DETACH);
    CliTest::TearDown();
  }
  bool Exists(const fs::path& p) {
    std::error_code ec;
    return fs::exists(fs::symlink_status(p, ec));
  }
};

// 1. The lock file is never followed through a link, never a user's file.
TEST_F(Round4, Item01ASymbolicLinkAtTheLockPathIsRefusedAndLeftAlone) {
  std::ofstream(dir_ / "thesis.txt") << "my thesis\n";
  fs::create_symlink(dir_ / "thesis.txt", dir_ / ".out.lock");
  ExpectBadInput("run " + kModes, ".out.lock: is a symbolic link, not the tool's lock file; nothing written");
  EXPECT_EQ(Read(dir_ / "thesis.txt"), "my thesis\n");
  EXPECT_TRUE(fs::is_symlink(dir_ / ".out.lock"));
}

TEST_F(Round4, Item01AHardLinkAtTheLockPathIsRefusedAndLeftAlone) {
  std::ofstream(dir_ / "data.txt") << "measurements\n";
  fs::create_hard_link(dir_ / "data.txt", dir_ / ".out.lock");
  ExpectBadInput("run " + kModes, ".out.lock: has 2 hard links, so it is not the tool's lock file");
  EXPECT_EQ(Read(dir_ / "data.txt"), "measurements\n");
  EXPECT_EQ(fs::hard_link_count(dir_ / "data.txt"), 2u);
}

TEST_F(Round4, Item01AFifoAtTheLockPathIsRefusedAndKept) {
  ASSERT_EQ(::mkfifo((dir_ / ".out.lock").c_str(), 0644), 0);
  ExpectBadInput("run " + kModes, ".out.lock: is a FIFO, not the tool's lock file; nothing written");
  EXPECT_TRUE(fs::is_fifo(dir_ / ".out.lock"));
}

TEST_F(Round4, Item01AFileWithOtherContentIsNotALockFile) {
  std::ofstream(dir_ / ".out.lock") << "notes on the lock\n";
  ExpectBadInput("run " + kModes, ".out.lock: holds something other than a pid, so it is not the tool's lock file");
  EXPECT_EQ(Read(dir_ / ".out.lock"), "notes on the lock\n");
}

TEST_F(Round4, Item01AStaleLockFileOfADeadRunIsTakenAndRemoved) {
  std::ofstream(dir_ / ".out.lock") << "4194000\n";  // above the default pid_max: never a live process here
  ASSERT_EQ(Antenna("run " + kModes + " --quiet --out " + (dir_ / "out").string()), 0) << Err();
  EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.json"));
  EXPECT_FALSE(Exists(dir_ / ".out.lock"));
}

// 2. A staging folder is known by the marker that names its output folder,
// not by its name: another job's output called so is never removed.
TEST_F(Round4, Item02AJobOutputNamedLikeAStagingFolderIsKept) {
  const fs::path named = dir_ / ".x.staging-4194000";  // a dead pid's name
  ASSERT_EQ(Antenna("run " + kModes + " --quiet --out " + named.string()), 0) << Err();
  const std::string summary = Read(named / "summary.json");
  ASSERT_EQ(Antenna("run " + kModes + " --quiet --out " + (dir_ / "x").string()), 0) << Err();
  EXPECT_EQ(Read(named / "summary.json"), summary);
  // A real leftover of a killed run of x (its marker names x) is removed.
  const fs::path leftover = dir_ / ".x.staging-4194001";
  fs::create_directories(leftover);
  std::ofstream(leftover / ".antenna-output") << "{\"output_folder\": \"x\"}\n";
  std::ofstream(leftover / "summary.json") << "{}\n";
  ASSERT_EQ(Antenna("run " + kModes + " --quiet --out " + (dir_ / "x").string()), 0) << Err();
  EXPECT_FALSE(Exists(leftover));
  EXPECT_EQ(Read(named / "summary.json"), summary);
}

TEST_F(Round4, Item02TheMarkerNamesTheOutputFolder) {
  ASSERT_EQ(Antenna("run " + kModes + " --quiet --out " + (dir_ / "x").string()), 0) << Err();
  const nlohmann::json marker = nlohmann::json::parse(Read(dir_ / "x" / ".antenna-output"));
  EXPECT_EQ(marker["output_folder"], "x");
}

// 3. A design whose loop is not stable is a failure with its own termination.
TEST_F(Round4, Item03ADesignThatDoesNotStabiliseItsLoopIsExit3) {
  const fs::path out = dir_ / "out";
  // The dish angle alone through the roll-off cannot move the rigid pitch
  // mode off the axis: the solver converges at max Re lambda ~ +2e-8 1/s.
  EXPECT_EQ(Antenna("run " + kRollOff + " --quiet --set design.measured_states=[th4_rad] --out " + out.string()), 3)
      << Err();
  EXPECT_EQ(Lines(Err()), 1) << Err();
  EXPECT_NE(Err().find("the designed loop is not stable"), std::string::npos) << Err();
  const nlohmann::json s = Summary(out);
  EXPECT_EQ(s["success"], false);
  EXPECT_EQ(s["termination"], "unstable_loop");
  EXPECT_EQ(s["closed_loop"]["stable"], false);
  EXPECT_LE(s["closed_loop"]["slowest_decay_rate_per_s"].get<double>(), 1e-6);
}

// 4. A run cut short writes no values of its part as results.
TEST_F(Round4, Item04And08VerificationCutShortHasNoValuesAndLateStartsDoNoWork) {
  const fs::path out = dir_ / "out";
  // 256 starts on 4001 samples take far longer than 1 s, the own maneuver
  // before them some milliseconds: the limit falls inside the starts, and
  // the verification starts after it and stops at its first step.
  EXPECT_EQ(Antenna("run " + kMaxDamping +
                    " --quiet --time-limit 1 --set design.threads=1 --set design.starts=256 --set design.samples=4001 "
                    "--out " + out.string()),
            3)
      << Err();
  const nlohmann::json s = Summary(out);
  EXPECT_EQ(s["termination"], "time_limit");
  ASSERT_TRUE(s.contains("verification")) << s.dump(1);
  for (const char* run : {"linear", "nonlinear_clipped"}) {
    const nlohmann::json& v = s["verification"][run];
    EXPECT_EQ(v["termination"], "time_limit") << run;
    for (const char* value : {"peak_torque_Nm", "final_energy_J", "peak_dish_angle_rad", "settling_time_s", "saturated"}) {
      EXPECT_FALSE(v.contains(value)) << run << " " << value;
    }
    EXPECT_TRUE(v.contains("reached_s")) << run;
  }
  EXPECT_FALSE(s.contains("peak_torque_Nm"));
  EXPECT_FALSE(s.contains("settling_time_s"));
  // 8. The starts after the limit do no work: on one thread, from the first
  // start that began after it on, every start is not started, with no
  // evaluation and no objective (before: each built its formulation and
  // re-checked twice at 10 times the samples).
  const nlohmann::json& starts = s["starts"];
  ASSERT_EQ(starts.size(), 256u);
  size_t first = starts.size();
  for (size_t k = 0; k < starts.size(); ++k) {
    if (starts[k].value("started", true) == false) {
      first = k;
      break;
    }
  }
  ASSERT_LT(first, starts.size());
  for (size_t k = first; k < starts.size(); ++k) {
    EXPECT_EQ(starts[k]["started"], false) << k;
    EXPECT_EQ(starts[k]["termination"], "time_limit") << k;
    EXPECT_EQ(starts[k]["evaluations"], 0) << k;
    EXPECT_FALSE(starts[k].contains("objective")) << k;
    EXPECT_FALSE(starts[k].contains("objective_at_start")) << k;
  }
}

// 5. A signal leaves neither the lock file nor the parent folders the job made.
TEST_F(Round4, Item05SignalsLeaveNoLockAndNoParents) {
  for (int signal_number : {SIGTERM, SIGINT, SIGHUP}) {
    const fs::path out = dir_ / "new" / "deep" / "out";
    const std::string problem = Problem(kLongManeuver);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      const int null_fd = ::open("/dev/null", O_RDWR);
      ::dup2(null_fd, 0);
      ::dup2(null_fd, 1);
      ::dup2(null_fd, 2);
      ::execl(ANTENNA_CLI, ANTENNA_CLI, "run", problem.c_str(), "--quiet", "--out", out.c_str(),
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // The claim is made (its lock file exists, pid written) before the long integration.
    bool claimed = false;
    for (int i = 0; i < 3000 && !claimed; ++i) {
      claimed = Exists(dir_ / "new" / "deep" / ".out.lock") && fs::file_size(dir_ / "new" / "deep" / ".out.lock") > 0;
      if (!claimed) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(claimed);
    ASSERT_EQ(::kill(child, signal_number), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status)) << signal_number;
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal_number);
    EXPECT_FALSE(Exists(dir_ / "new")) << "signal " << signal_number;
  }
}

// 6. A full disk when the lock's pid is written: no lock, no parents left.
TEST_F(Round4, Item06DiskFullWhenTheLockIsWrittenLeavesNothing) {
  const fs::path tmpfs = dir_ / "tmpfs";
  fs::create_directories(tmpfs);
  if (::geteuid() != 0 || ::mount("tmpfs", tmpfs.c_str(), "tmpfs", 0, "size=64k") != 0) {
    GTEST_SKIP() << "needs root to mount a 64 KiB tmpfs";
  }
  {  // fill it: the next byte written fails with ENOSPC
    std::ofstream fill(tmpfs / "fill", std::ios::binary);
    const std::string block(4096, 'x');
    for (int i = 0; i < 64 && fill; ++i) fill << block;
  }
  const fs::path out = tmpfs / "new" / "deep" / "out";
  const int code = Antenna("run " + kModes + " --quiet --out " + out.string());
  EXPECT_EQ(code, 1) << Err();
  EXPECT_EQ(Lines(Err()), 1) << Err();
  EXPECT_NE(Err().find("No space left on device"), std::string::npos) << Err();
  EXPECT_FALSE(Exists(tmpfs / "new"));
}

// 7. Another claim's probe of its parents (a shared flock held for a moment)
// does not refuse a legitimate claim.
TEST_F(Round4, Item07AProbeOfTheLockDoesNotRefuseTheClaim) {
  const int fd = ::open((dir_ / ".dd.lock").c_str(), O_RDONLY | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_SH), 0);
  std::thread release([fd] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ::flock(fd, LOCK_UN);
    ::close(fd);
  });
  const int code = Antenna("run " + kModes + " --quiet --out " + (dir_ / "dd").string());
  release.join();
  EXPECT_EQ(code, 0) << Err();
  EXPECT_TRUE(fs::exists(dir_ / "dd" / "summary.json"));
  EXPECT_FALSE(Exists(dir_ / ".dd.lock"));
}

// 10. Symbolic links in --out: a linked parent is a folder, a loop is bad
// input, the output folder itself may not be a link.
TEST_F(Round4, Item10SymbolicLinksInTheOutputPath) {
  fs::create_directories(dir_ / "realdir");
  fs::create_directory_symlink(dir_ / "realdir", dir_ / "sl");
  ASSERT_EQ(Antenna("run " + kModes + " --quiet --out " + (dir_ / "sl" / "x").string()), 0) << Err();
  EXPECT_TRUE(fs::exists(dir_ / "realdir" / "x" / "summary.json"));
  EXPECT_FALSE(Exists(dir_ / "realdir" / ".x.lock"));
  // A relative link (results -> ../scratch) from inside its folder.
  fs::create_directories(dir_ / "scratch");
  fs::create_directories(dir_ / "proj");
  fs::create_directory_symlink("../scratch", dir_ / "proj" / "results");
  ASSERT_EQ(Antenna("run " + kModes + " --quiet --out results/y", "", (dir_ / "proj").string()), 0) << Err();
  EXPECT_TRUE(fs::exists(dir_ / "scratch" / "y" / "summary.json"));
  // A loop of links.
  fs::create_directory_symlink(dir_ / "loop7", dir_ / "loop7");
  EXPECT_EQ(Antenna("run " + kModes + " --out " + (dir_ / "loop7" / "x").string()), 2);
  EXPECT_NE(Err().find("loop7: a loop of symbolic links, not a folder; nothing written"), std::string::npos) << Err();
  EXPECT_EQ(Lines(Err()), 1) << Err();
  // The output folder itself a link to a folder: refused, the folder kept.
  fs::create_directory_symlink(dir_ / "realdir" / "x", dir_ / "link");
  EXPECT_EQ(Antenna("run " + kModes + " --out " + (dir_ / "link").string()), 2);
  EXPECT_NE(Err().find("link: is a symbolic link; an output folder must be a folder of its own"), std::string::npos)
      << Err();
  EXPECT_TRUE(fs::exists(dir_ / "realdir" / "x" / "summary.json"));
}

// 19. The slew design on a user's own system (the dish 20 % heavier, the
// mast base 15 % softer): the window constraint binds; the failure says by
// how much and which window the profile reaches, that window is met, and
// the profile is evaluated by a slew job from its exported keys alone.
TEST_F(Round4, Item19ASlewDesignThatMissesItsWindowSaysWhichItReaches) {
  const std::string problem = kSource + "/problems/slew/consistent-ei-corrected-eigop.yaml";
  const std::string own = " --set model.antenna.dish_mass_kg=435.0264 --set model.mast.base_stiffness_Nm_per_rad=1.58695e6";
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Antenna("run " + problem + " --quiet" + own + " --out " + out.string()), 3) << Err();
  EXPECT_EQ(Lines(Err()), 1) << Err();
  EXPECT_NE(Err().find("urad above the bound; within it from "), std::string::npos) << Err();
  const nlohmann::json s = Summary(out);
  EXPECT_EQ(s["termination"], "infeasible");
  const nlohmann::json& binding = s["design"]["binding"];
  EXPECT_EQ(binding["constraint"], "window");
  EXPECT_NEAR(binding["bound_rad"].get<double>(), 10e-6, 1e-18);
  EXPECT_GT(binding["excess_rad"].get<double>(), 0.0);
  const double within = binding["within_bound_after_s"].get<double>();
  // The window reached against the verification's own time to quiet (the
  // slew job: other tolerances, 0.1 s outputs; the design samples 0.05 s).
  EXPECT_NEAR(s["slew_end_s"].get<double>() + within, s["time_to_quiet_s"].get<double>(), 0.1);

  // That window is met: a delay just past it converges.
  const fs::path met = dir_ / "met";
  char delay[64];
  std::snprintf(delay, sizeof delay, " --set design.window_delay_s=%.3f", within + 0.1);
  ASSERT_EQ(Antenna("run " + problem + " --quiet" + own + delay + " --out " + met.string()), 0) << Err();
  EXPECT_EQ(Summary(met)["design"]["converged"], true);

  // The exported profile evaluated by a slew job: the same slew, the same
  // time to quiet (rounding of the trim through urad: 1e-9 s).
  const nlohmann::json keys = s["design"]["profile_as_slew_job"];
  std::string text = Read(problem);
  text = text.substr(0, text.find("design:"));
  const size_t kind = text.find("kind: slew_design");
  ASSERT_NE(kind, std::string::npos);
  text.replace(kind, std::string("kind: slew_design").size(), "kind: slew");
  text += "  profile: " + keys.dump() + "\n";
  const fs::path evaluated = dir_ / "evaluated";
  ASSERT_EQ(Antenna("run " + Problem(text, "slew.yaml") + " --quiet" + own + " --out " + evaluated.string()), 0)
      << Err() << text;
  const nlohmann::json e = Summary(evaluated);
  EXPECT_NEAR(e["slew_end_s"].get<double>(), s["slew_end_s"].get<double>(), 1e-9);
  EXPECT_NEAR(e["time_to_quiet_s"].get<double>(), s["time_to_quiet_s"].get<double>(), 1e-9);
}

// 14. A job folder holding what is not a regular file: the message names it.
TEST_F(Round4, Item14TheRefusalNamesWhatWasFound) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Antenna("run " + kModes + " --quiet --out " + out.string()), 0) << Err();
  fs::create_symlink("/etc/hostname", out / "l");
  EXPECT_EQ(Antenna("run " + kModes + " --out " + out.string()), 2);
  EXPECT_NE(Err().find("(a symbolic link 'l' inside it)"), std::string::npos) << Err();
  fs::remove(out / "l");
  ASSERT_EQ(::mkfifo((out / "f").c_str(), 0644), 0);
  EXPECT_EQ(Antenna("run " + kModes + " --out " + out.string()), 2);
  EXPECT_NE(Err().find("(a FIFO 'f' inside it)"), std::string::npos) << Err();
  EXPECT_TRUE(fs::is_fifo(out / "f"));
}

}  // namespace
