// The drivers (reproduce, run --shard, merge, golden) trusted with folders
// and with the golden files: items 11, 12, 13 and 24 of issue 31, each
// through the real CLI as a user meets it (MatchNearest also directly).
// design/inputs.md ("The drivers") lists every case with its exit code and
// message.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_test_support.h"
#include "drivers/golden.h"

namespace {

namespace fs = std::filesystem;
const std::string kSource = ANTENNA_SOURCE_DIR;
const std::string kReport = kSource + "/problems/report-1992";

class DriversReliability : public antenna::testing::CliTest {
 protected:
  DriversReliability() : CliTest("antenna-drivers-") {}

  // A Monte Carlo of 20 members (a second or so).
  std::string MonteCarlo() {
    return Problem(
        "name: t/mc\nkind: montecarlo\nvariant: consistent\n"
        "montecarlo:\n  gains: {units: report, values: [-0.02962710727, 0.02306327029, 0.002000000064, "
        "-0.002703838458, 0.01087222561, -0.01886248382, 0.002161643749, 0.002044325121]}\n"
        "uncertainty:\n  sampling: random\n  samples: 20\n  seed: 1\n"
        "  parameters: {mast: {base_stiffness_Nm_per_rad: {factor: [0.8, 1.2]}}}\n",
        "mc.yaml");
  }
  nlohmann::json ReadJson(const fs::path& p) { return nlohmann::json::parse(Read(p)); }
  void WriteJson(const fs::path& p, const nlohmann::json& j) { std::ofstream(p) << j.dump(2) << "\n"; }
  // A folder of golden files holding `file` (one of tests/golden) as `j`.
  fs::path GoldenDir(const nlohmann::json& j, const std::string& name = "g.json") {
    const fs::path golden = dir_ / "golden";
    fs::create_directories(golden);
    WriteJson(golden / name, j);
    return golden;
  }
  nlohmann::json Golden(const std::string& name) { return ReadJson(kSource + "/tests/golden/" + name); }
};

// 11. reproduce --out claims every problem's folder before the first job
// runs: a user's folder as one target is exit 2 with nothing written (it
// used to commit the other problems' folders first).
TEST_F(DriversReliability, Item11ReproduceOutChecksEveryTargetBeforeTheWork) {
  const fs::path problems = dir_ / "problems", out = dir_ / "R";
  fs::create_directories(problems);
  fs::copy_file(kReport + "/modes-blocked.yaml", problems / "modes-blocked.yaml");  // runs first
  fs::copy_file(kReport + "/modes-free.yaml", problems / "modes-free.yaml");
  fs::create_directories(out / "report-1992" / "modes-free");
  std::ofstream(out / "report-1992" / "modes-free" / "notes.txt") << "mine\n";
  EXPECT_EQ(Antenna("reproduce --problems " + problems.string() + " --out " + out.string()), 2) << Err();
  EXPECT_NE(Err().find("holds something other than a job's output"), std::string::npos) << Err();
  EXPECT_EQ(Lines(Err()), 1) << Err();
  EXPECT_EQ(Out(), "");
  EXPECT_FALSE(fs::exists(out / "report-1992" / "modes-blocked")) << "written before the refusal";
  EXPECT_EQ(Read(out / "report-1992" / "modes-free" / "notes.txt"), "mine\n");

  // Two problems of one name would write one folder twice: exit 2 first.
  fs::remove_all(out);
  std::ofstream(problems / "modes-free-again.yaml") << Read(kReport + "/modes-free.yaml");
  EXPECT_EQ(Antenna("reproduce --problems " + problems.string() + " --out " + out.string()), 2) << Err();
  EXPECT_NE(Err().find("two problems name report-1992/modes-free ("), std::string::npos) << Err();
  EXPECT_EQ(Lines(Err()), 1) << Err();
  EXPECT_FALSE(fs::exists(out));

  // Usable targets: every folder written, as before.
  fs::remove(problems / "modes-free-again.yaml");
  ASSERT_EQ(Antenna("reproduce --problems " + problems.string() + " --out " + out.string()), 0) << Err();
  EXPECT_TRUE(fs::exists(out / "report-1992" / "modes-blocked" / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "report-1992" / "modes-free" / "summary.json"));
}

// 12. --shard 0/1 (and --shard 1 with SLURM_ARRAY_TASK_ID=0) is a shard:
// its own folder results/<name>-shards/shard-0-of-1, never the single
// run's, and antenna merge takes it.
TEST_F(DriversReliability, Item12OneShardIsAShard) {
  const std::string file = MonteCarlo();
  ASSERT_EQ(Antenna("run " + file + " --shard 0/1 --quiet", "", dir_.string()), 0) << Err();
  const fs::path shard = dir_ / "results" / "t" / "mc-shards" / "shard-0-of-1";
  EXPECT_FALSE(fs::exists(dir_ / "results" / "t" / "mc")) << "a shard wrote the single run's folder";
  ASSERT_TRUE(fs::exists(shard / "summary.json"));
  const nlohmann::json s = Summary(shard);
  EXPECT_EQ(s["shard"]["count"], 1);
  EXPECT_EQ(s["shard"]["first_member"], 0);
  EXPECT_EQ(s["shard"]["end_member"], 20);
  EXPECT_TRUE(fs::exists(shard / "problem.yaml"));
  ASSERT_EQ(Antenna("merge " + shard.string() + " --no-plots --out " + (dir_ / "merged").string()), 0) << Err();
  ASSERT_EQ(Antenna("run " + file + " --quiet --no-plots --out " + (dir_ / "whole").string()), 0) << Err();
  EXPECT_EQ(Read(dir_ / "merged" / "members.csv"), Read(dir_ / "whole" / "members.csv"));
  EXPECT_EQ(Summary(dir_ / "merged")["stable_fraction"], Summary(dir_ / "whole")["stable_fraction"]);

  fs::remove_all(dir_ / "results");
  ASSERT_EQ(Antenna("run " + file + " --shard 1 --quiet", "env SLURM_ARRAY_TASK_ID=0", dir_.string()), 0) << Err();
  EXPECT_TRUE(fs::exists(shard / "summary.json"));
  EXPECT_FALSE(fs::exists(dir_ / "results" / "t" / "mc"));

  // A job that cannot be divided is refused with one shard as with two.
  ExpectBadInput("run " + kReport + "/modes-free.yaml --shard 0/1", "--shard: only montecarlo jobs divide");
}

// 13. Shards of other code (the summaries' tool.version or build_type) are
// refused like shards of another job: among themselves and against the
// merging tool.
TEST_F(DriversReliability, Item13MergeRefusesShardsOfOtherCode) {
  const std::string file = MonteCarlo();
  const fs::path s0 = dir_ / "s0", s1 = dir_ / "s1";
  ASSERT_EQ(Antenna("run " + file + " --shard 0/2 --quiet --out " + s0.string()), 0) << Err();
  ASSERT_EQ(Antenna("run " + file + " --shard 1/2 --quiet --out " + s1.string()), 0) << Err();
  const nlohmann::json summary1 = Summary(s1);
  const std::string merge = "merge " + s0.string() + " " + s1.string() + " --no-plots";

  nlohmann::json j = summary1;
  j["tool"]["version"] = "0.0.9";
  WriteJson(s1 / "summary.json", j);
  ExpectBadInput(merge, "s1: a shard of other code (computed by antenna 0.0.9 (");
  j = summary1;
  j["tool"]["build_type"] = "OtherBuild";
  WriteJson(s1 / "summary.json", j);
  ExpectBadInput(merge, "s1: a shard of other code (computed by antenna " + summary1["tool"]["version"].get<std::string>() +
                            " (OtherBuild); the first folder's by");
  j = summary1;
  j.erase("tool");
  WriteJson(s1 / "summary.json", j);
  ExpectBadInput(merge, "s1/summary.json: the tool that computed the shard");
  // Both of the same other code: not the merging tool's.
  nlohmann::json j0 = Summary(s0);
  j0["tool"]["version"] = "0.0.9";
  WriteJson(s0 / "summary.json", j0);
  j = summary1;
  j["tool"]["version"] = "0.0.9";
  WriteJson(s1 / "summary.json", j);
  ExpectBadInput(merge, "s0: a shard of other code (computed by antenna 0.0.9 (");
  EXPECT_NE(Err().find("; this merge is antenna "), std::string::npos) << Err();
  // The shards as they were: merged.
  j0["tool"] = summary1["tool"];
  WriteJson(s0 / "summary.json", j0);
  WriteJson(s1 / "summary.json", summary1);
  EXPECT_EQ(Antenna(merge + " --out " + (dir_ / "out").string()), 0) << Err();
}

// 24. The golden checker: eigenvalues matched by the nearest unique
// assignment, not by position.
TEST(GoldenMatch, NearestAssignmentFollowsSwappedEigenvalues) {
  using C = std::complex<double>;
  // Three pairs within 5e-4 of each other (report-1992 max_decay's), the
  // computed list in another order and moved by 1e-9.
  const std::vector<C> golden = {{-1.1000, -0.2200}, {-1.1003, -0.2202}, {-1.1001, -0.2204}, {-0.5, 3.0}};
  const std::vector<C> computed = {golden[2] + 1e-9, golden[0] - 1e-9, {-0.5, 3.0}, golden[1] + C(0, 1e-9)};
  EXPECT_EQ(antenna::MatchNearest(golden, computed), (std::vector<int>{1, 3, 0, 2}));
  // Greedy by nearest would pair 1.0 with 0.6 (0.4 apart) and leave 0
  // with 1.9; the least sum pairs 0 with 0.6 and 1.0 with 1.9 (1.5 in all,
  // not 2.3).
  const std::vector<C> a = {{0.0, 0.0}, {1.0, 0.0}};
  const std::vector<C> b = {{1.9, 0.0}, {0.6, 0.0}};
  EXPECT_EQ(antenna::MatchNearest(a, b), (std::vector<int>{1, 0}));
  // Lists of other lengths: an entry without a partner is -1.
  EXPECT_EQ(antenna::MatchNearest(golden, {golden[3], golden[1]}), (std::vector<int>{-1, 1, -1, 0}));
  EXPECT_EQ(antenna::MatchNearest({golden[3], golden[1]}, golden), (std::vector<int>{3, 1}));
  EXPECT_EQ(antenna::MatchNearest({}, golden), std::vector<int>{});
}

TEST_F(DriversReliability, Item24GoldenMatchesSwappedEigenvaluesAndChecksLengths) {
  const nlohmann::json base = Golden("consistent--eigop-10pct.json");
  ASSERT_GE(base["closed_loop_eigenvalues"].size(), 2u);
  // Two eigenvalues swapped in the golden list: the same result (it was
  // exit 3, compared by position).
  nlohmann::json swapped = base;
  std::swap(swapped["closed_loop_eigenvalues"][0], swapped["closed_loop_eigenvalues"][1]);
  EXPECT_EQ(Antenna("golden --dir " + GoldenDir(swapped).string()), 0) << Out() << Err();

  // A gain more than computed (it was exit 1, internal error), an
  // eigenvalue less (it passed): a change, exit 3, with a count row.
  nlohmann::json longer = base;
  longer["gains_report_units"].push_back(0.5);
  EXPECT_EQ(Antenna("golden --dir " + GoldenDir(longer).string()), 3) << Out() << Err();
  EXPECT_NE(Out().find("gains.count"), std::string::npos) << Out();
  EXPECT_EQ(Lines(Err()), 1) << Err();
  nlohmann::json shorter = base;
  shorter["closed_loop_eigenvalues"].erase(shorter["closed_loop_eigenvalues"].size() - 1);
  EXPECT_EQ(Antenna("golden --dir " + GoldenDir(shorter).string()), 3) << Out() << Err();
  EXPECT_NE(Out().find("eigenvalues.count"), std::string::npos) << Out();

  // A pair that is not [re, im], a key the checker does not read (the
  // former optimized_build_only): bad input.
  nlohmann::json odd = base;
  odd["closed_loop_eigenvalues"][0] = nlohmann::json::array({1.0});
  EXPECT_EQ(Antenna("golden --dir " + GoldenDir(odd).string()), 2) << Err();
  EXPECT_NE(Err().find("entry 1 is not one [re, im] pair"), std::string::npos) << Err();
  nlohmann::json many = base;
  many["closed_loop_eigenvalues"] = nlohmann::json::array();
  for (int k = 0; k < 1001; ++k) many["closed_loop_eigenvalues"].push_back({-1.0, 0.001 * k});
  EXPECT_EQ(Antenna("golden --dir " + GoldenDir(many).string()), 2) << Err();
  EXPECT_NE(Err().find("closed_loop_eigenvalues: more than 1000 eigenvalues"), std::string::npos) << Err();
  nlohmann::json unknown = base;
  unknown["optimized_build_only"] = true;
  EXPECT_EQ(Antenna("golden --dir " + GoldenDir(unknown).string()), 2) << Err();
  EXPECT_NE(Err().find("optimized_build_only: unknown key of a golden file"), std::string::npos) << Err();
  EXPECT_EQ(Lines(Err()), 1) << Err();
}

// --update on a copy (never on tests/golden): a changed file is rewritten
// with the computed values and then passes; a fixed entry is never
// rewritten, and --update says so with exit 3.
TEST_F(DriversReliability, Item24GoldenUpdateRewritesACopy) {
  const nlohmann::json base = Golden("consistent--eigop-10pct.json");
  nlohmann::json changed = base;
  changed["gains_report_units"][0] = base["gains_report_units"][0].get<double>() * 1.5;
  changed["closed_loop_eigenvalues"].erase(0);
  const fs::path golden = GoldenDir(changed);
  EXPECT_EQ(Antenna("golden --dir " + golden.string()), 3) << Out() << Err();
  ASSERT_EQ(Antenna("golden --dir " + golden.string() + " --update"), 0) << Out() << Err();
  EXPECT_NE(Out().find("updated " + (golden / "g.json").string()), std::string::npos) << Out();
  const nlohmann::json rewritten = ReadJson(golden / "g.json");
  EXPECT_EQ(rewritten["why"], base["why"]);
  EXPECT_EQ(rewritten["gain_tolerance_rel"], base["gain_tolerance_rel"]);
  ASSERT_EQ(rewritten["gains_report_units"].size(), base["gains_report_units"].size());
  for (size_t i = 0; i < base["gains_report_units"].size(); ++i) {
    const double g = base["gains_report_units"][i].get<double>();
    EXPECT_NEAR(rewritten["gains_report_units"][i].get<double>(), g, 1e-7 * std::abs(g)) << i;
  }
  EXPECT_EQ(rewritten["closed_loop_eigenvalues"].size(), base["closed_loop_eigenvalues"].size());
  EXPECT_EQ(Antenna("golden --dir " + golden.string()), 0) << Out() << Err();

  nlohmann::json fixed = Golden("report-1992--printed-gain-vector.json");
  fixed["gains_report_units"][0] = fixed["gains_report_units"][0].get<double>() * 1.5;
  const fs::path fixed_dir = GoldenDir(fixed, "fixed.json");
  const std::string before = Read(fixed_dir / "fixed.json");
  fs::remove(fixed_dir / "g.json");
  EXPECT_EQ(Antenna("golden --dir " + fixed_dir.string() + " --update"), 3) << Out() << Err();
  EXPECT_NE(Err().find("1 fixed golden file(s) outside tolerance, not rewritten: fixed.json"), std::string::npos)
      << Err();
  EXPECT_EQ(Read(fixed_dir / "fixed.json"), before);
}

// The golden files of the two unique optima (min_norm, the collocated
// max_decay) are there and name what they run.
TEST(GoldenFiles, TheUniqueOptimaHaveGoldenFiles) {
  const auto read = [](const std::string& name) {
    std::ifstream in(kSource + "/tests/golden/" + name);
    return nlohmann::json::parse(in);
  };
  const nlohmann::json min_norm = read("consistent--min-norm-10pct.json");
  EXPECT_EQ(min_norm["problem"], "problems/consistent/min-peak-torque-10pct.yaml");
  EXPECT_EQ(min_norm["overrides"], nlohmann::json::array({"design.method=min_norm"}));
  const nlohmann::json collocated = read("consistent--max-decay-collocated-30Nm.json");
  EXPECT_EQ(collocated["problem"], "problems/consistent/max-decay-collocated-30Nm.yaml");
  for (const nlohmann::json* g : {&min_norm, &collocated}) {
    EXPECT_EQ((*g)["gains_report_units"].size(), 8u);
    EXPECT_EQ((*g)["closed_loop_eigenvalues"].size(), 8u);
    EXPECT_TRUE((*g)["why"].is_string());
  }
}

}  // namespace
