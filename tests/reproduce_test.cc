// The report reproduction as a test: every published row of
// problems/report-1992 inside its tolerance (the same check `antenna
// reproduce` makes), and the command-line contract around it.

#include "drivers/reproduce.h"

#include <gtest/gtest.h>

#include "jobs/design_job.h"
#include "summary_values.h"
#include "test_folder.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace antenna {
namespace {

namespace fs = std::filesystem;
const std::string kReportProblems = std::string(ANTENNA_SOURCE_DIR) + "/problems/report-1992";
const std::string kConsistentProblems = std::string(ANTENNA_SOURCE_DIR) + "/problems/consistent";

TEST(Reproduce, EveryPublishedNumberOfTheReportIsInsideItsTolerance) {
  const ReproductionReport report = Reproduce(kReportProblems);
  EXPECT_GE(report.problems.size(), 4u);
  int checked = 0;
  for (const ReproductionRow& row : report.rows) {
    if (!row.checked) continue;
    ++checked;
    EXPECT_TRUE(row.passed) << row.problem << ": " << row.quantity << ": report " << row.printed
                            << ", computed " << row.computed << ", tolerance "
                            << row.tolerance_abs;
  }
  // All eight table frequencies, 6 ratios, 5 idealisation numbers, 2
  // crossovers, 3 roots, and the three cases of 4.4.
  EXPECT_GE(checked, 70);
  EXPECT_TRUE(report.AllPassed());
}

// The committed problems of the consistent model (but the robust design:
// RobustDesign.CommittedProblemsRun) give the values of their committed
// results (results/consistent/<name>/summary.json); the two without one
// their published objective, inside their torque limit.
TEST(Reproduce, ConsistentProblemsRun) {
  const fs::path results = fs::path(ANTENNA_SOURCE_DIR) / "results" / "consistent";
  int run = 0, compared = 0;
  for (const auto& entry : fs::directory_iterator(kConsistentProblems)) {
    if (entry.path().extension() != ".yaml") continue;
    const Problem p = LoadProblem(entry.path().string());
    if (std::holds_alternative<DesignJobInput>(p.input) && std::get<DesignJobInput>(p.input).robust) continue;
    const std::string name = entry.path().stem().string();
    const JobOutput out = RunProblem(p);
    ++run;
    EXPECT_TRUE(out.success) << name << ": " << out.failure;
    EXPECT_EQ(out.summary["problem"], "consistent/" + name);
    const fs::path committed = results / name / "summary.json";
    if (fs::exists(committed)) {
      // Not the solver's counts nor its per-start results (they change
      // with the build: the golden tests hold the gains).
      const int values = antenna::testing::ExpectSameValues(
          antenna::testing::CommittedSummary(committed), out.summary, name,
          {"evaluations", "iterations", "steps", "rhs_evaluations", "starts"});
      EXPECT_GE(values, 60) << name;
      ++compared;
    } else {
      // The objectives design/gain-design.md publishes for them (the same
      // to the last digit in the Release and the sanitizer build).
      const std::map<std::string, double> published = {{"max-damping-30Nm", 0.36500388811201856},
                                                       {"max-decay-collocated-30Nm", 0.031269419946090116}};
      ASSERT_EQ(published.count(name), 1u) << name << ": no committed result and no published objective";
      EXPECT_EQ(out.summary["termination"], "converged") << name;
      EXPECT_NEAR(out.summary["objective"].get<double>(), published.at(name), 1e-6 * published.at(name)) << name;
      EXPECT_EQ(out.summary["gains"]["report_units"].size(), 8u) << name;
      EXPECT_TRUE(out.summary["closed_loop"]["stable"].get<bool>()) << name;
      EXPECT_LE(out.summary["peak_torque_Nm"].get<double>(), 30.0 * (1 + 1e-9)) << name;
      ++compared;
    }
  }
  EXPECT_EQ(run, 10);
  EXPECT_EQ(compared, 10);
}

TEST(Reproduce, AWrongPublishedValueFails) {
  const fs::path dir = antenna::testing::FreshTestFolder("reproduce-");
  std::ofstream(dir / "case.yaml")
      << "name: t/case\nkind: modes\nvariant: report-1992\npublished:\n"
         "  - {quantity: 'mode 4', path: /modes/3/omega_rad_s, printed: '9.9372'}\n";
  const ReproductionReport report = Reproduce(dir.string());
  ASSERT_EQ(report.rows.size(), 1u);
  EXPECT_FALSE(report.rows[0].passed);  // 9.9362 is right: one digit off must fail
  EXPECT_EQ(report.failures, 1);
  fs::remove_all(dir);
}

// The CLI contract: bad input -> one line on stderr, exit code 2, no output.
class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = antenna::testing::FreshTestFolder("cli-test-");
  }
  void TearDown() override { fs::remove_all(dir_); }
  int Antenna(const std::string& args) {
    const std::string cmd = std::string(ANTENNA_CLI) + " " + args + " > " + (dir_ / "stdout").string() +
                            " 2> " + (dir_ / "stderr").string() + " < /dev/null";
    const int status = std::system(cmd.c_str());
    return WEXITSTATUS(status);
  }
  std::string Stderr() {
    std::ifstream in(dir_ / "stderr");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  fs::path dir_;
};

TEST_F(Cli, BadInputExitsWithCode2AndWritesNothing) {
  std::ofstream(dir_ / "bad.yaml") << "kind: modes\nmodel:\n  mast:\n    length_m: -60\n";
  const fs::path out = dir_ / "out";
  EXPECT_EQ(Antenna("run " + (dir_ / "bad.yaml").string() + " --out " + out.string()), 2);
  const std::string err = Stderr();
  EXPECT_NE(err.find("bad.yaml:4: model.mast.length_m: must be in [0.01, 10000] m, got -60"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, GoodInputWritesSummaryAndNoTemporaryFiles) {
  const fs::path out = dir_ / "out";
  EXPECT_EQ(Antenna("run " + kReportProblems + "/modes-free.yaml --out " + out.string()), 0);
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "eigenvalues.csv"));
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
  }
}

TEST_F(Cli, ReproduceExitsZeroOnTheReportProblems) {
  EXPECT_EQ(Antenna("reproduce --problems " + kReportProblems), 0);
}

TEST_F(Cli, MissingFileIsBadInput) {
  EXPECT_EQ(Antenna("run " + (dir_ / "nope.yaml").string()), 2);
  EXPECT_NE(Stderr().find("cannot read the problem file: No such file or directory"), std::string::npos);
}

}  // namespace
}  // namespace antenna
