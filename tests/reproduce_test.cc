// The report reproduction as a test: every published row of
// problems/report-1992 inside its tolerance (the same check `antenna
// reproduce` makes), and the command-line contract around it.

#include "drivers/reproduce.h"

#include <gtest/gtest.h>

#include "jobs/design_job.h"
#include "test_folder.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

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

TEST(Reproduce, ConsistentProblemsRun) {
  for (const auto& entry : fs::directory_iterator(kConsistentProblems)) {
    if (entry.path().extension() != ".yaml") continue;
    const Problem p = LoadProblem(entry.path().string());
    // A robust design runs for minutes: RobustDesign.CommittedProblemsRun
    // runs it with a smaller search and check.
    if (std::holds_alternative<DesignJobInput>(p.input) && std::get<DesignJobInput>(p.input).robust) continue;
    const JobOutput out = RunProblem(p);
    ASSERT_TRUE(out.summary.contains("kind")) << entry.path();
    if (out.summary.contains("success")) {
      EXPECT_TRUE(out.summary["success"].get<bool>()) << entry.path();
    } else if (out.summary.contains("termination")) {
      EXPECT_EQ(out.summary["termination"], "completed") << entry.path();
    }
  }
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
