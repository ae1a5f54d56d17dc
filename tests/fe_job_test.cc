// The fe_modes job: its committed problems, its truncation check, and its
// bad-input contract (one line, exit code 2, nothing written).

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drivers/run_job.h"
#include "kinds/problem.h"
#include "jobs/fe_modes_job.h"
#include "test_folder.h"

namespace antenna {
namespace {

namespace fs = std::filesystem;
const std::string kFeProblems = std::string(ANTENNA_SOURCE_DIR) + "/problems/fe";

TEST(FeModesJob, DefaultReductionMovesTheLowestEightEigenvaluesByLessThan1e6) {
  for (const char* name : {"spillover-free-gimbal.yaml", "spillover-free-gimbal-damped.yaml"}) {
    // The slew and the clipped responses: FeModesJob.SlewResponsesRun.
    const Problem p = LoadProblem(kFeProblems + "/" + name, {"fe_modes.response.enabled=false"});
    const JobOutput out = RunProblem(p);
    ASSERT_TRUE(out.summary["success"].get<bool>()) << name;
    ASSERT_GE(out.summary["controllers"].size(), 9u) << name;
    for (const auto& c : out.summary["controllers"]) {
      EXPECT_LT(c["fe"]["truncation_change_per_s"].get<double>(), 1e-6) << name << " " << c["name"];
    }
  }
}

TEST(FeModesJob, LoopMarginsOnTheFeMastOnlyForAStableLoop) {
  // With 0.5 % damping: margins at the motor through the sensors where the
  // FE closed loop is stable, none where it is not; the collocated design
  // (gimbal angle and rate) keeps a margin on the FE mast close to its 4-DOF
  // one, the full-state designs do not.
  const Problem p = LoadProblem(kFeProblems + "/spillover-free-gimbal-damped.yaml",
                                {"fe_modes.response.enabled=false", "fe_modes.cantilever_check=false", "plots=false"});
  const JobOutput out = RunProblem(p);
  ASSERT_TRUE(out.summary["success"].get<bool>());
  bool collocated = false;
  for (const auto& c : out.summary["controllers"]) {
    const bool stable = c["fe"]["stable"].get<bool>();
    EXPECT_EQ(c["fe"].contains("loop_margins"), stable) << c["name"];
    ASSERT_TRUE(c["four_dof"].contains("loop_margins")) << c["name"];  // every design is stable on its own model
    if (c["name"] == "consistent-max-decay-collocated-30Nm") {
      collocated = true;
      ASSERT_TRUE(stable);
      const double fe = c["fe"]["loop_margins"]["disk_gain_margin_dB"].get<double>();
      const double four = c["four_dof"]["loop_margins"]["disk_gain_margin_dB"].get<double>();
      EXPECT_GT(fe, 6.0);
      // The budget: the disk margin is set at 0.048 rad/s, far below the
      // first flexible mode (0.88 rad/s on the 4-DOF mast, 0.90 on the FE
      // one), where the flexible modes enter the loop quasi-statically with
      // weight (0.048 / 0.89)^2 = 2.9e-3; the two masts' first frequencies
      // differ by 2.1 % (4.2 % in stiffness), so the margin moves by about
      // 2.9e-3 x 4.2 % = 1.2e-4 of itself: 0.002 dB of 16.4 (measured 16.3696
      // against 16.3734, 0.0038 dB). 0.02 dB allows five times that and
      // fails a 1 % error in the FE loop's gains (it moves the margin by
      // 0.060 dB); the old +-50 % (8.2 dB) passed gains wrong by a third.
      EXPECT_NEAR(fe, four, 0.02);
      // The undamped 4-DOF loop crosses the negative real axis only at zeros
      // of L (|L| ~ 1e-14), where the phase is rounding: no gain margin.
      EXPECT_FALSE(c["four_dof"]["loop_margins"].contains("gain_margin_dB")) << c["four_dof"]["loop_margins"];
    }
  }
  EXPECT_TRUE(collocated);
}

TEST(FeModesJob, SystemFrequenciesConvergeWithTheMesh) {
  // 100 and 200 elements: the system's six lowest frequencies agree to the
  // h^4 error of the coarser mesh (about 1e-8 relative for these modes).
  std::vector<double> coarse, fine;
  for (int n : {100, 200}) {
    const Problem p = LoadProblem(kFeProblems + "/spillover-free-gimbal.yaml",
                                  {"fe_modes.mesh.elements=" + std::to_string(n), "fe_modes.cantilever_check=false",
                                   "fe_modes.response.enabled=false", "plots=false"});
    const JobOutput out = RunProblem(p);
    auto& target = n == 100 ? coarse : fine;
    for (int i = 0; i < 6; ++i) target.push_back(out.summary["frequencies"]["fe_rad_s"][i].get<double>());
  }
  EXPECT_LT(std::abs(coarse[0]), 1e-4);  // the free gimbal's rigid-body mode
  for (int i = 1; i < 6; ++i) EXPECT_NEAR(coarse[i] / fine[i], 1.0, 1e-6) << i;
}

TEST(FeModesJob, SlewResponsesRun) {
  // The committed problem's response part on one stable and one unstable
  // design: both complete, the unstable one saturates the motor.
  const Problem p = LoadProblem(kFeProblems + "/spillover-free-gimbal-damped.yaml", {"plots=false"});
  FeModesJobInput in = std::get<FeModesJobInput>(p.input);
  ASSERT_TRUE(in.response.enabled);
  std::vector<FeController> two;
  for (const FeController& c : in.controllers)
    if (c.name == "report-eigop-10pct" || c.name == "consistent-robust-max-decay-stiffness20") two.push_back(c);
  ASSERT_EQ(two.size(), 2u);
  in.controllers = two;
  in.cantilever_check = false;
  const FeModesJobResult r = RunFeModesJob(p.system, in);
  ASSERT_TRUE(r.slew.has_value());
  EXPECT_LT(r.slew->maneuver.energy_balance_error, 1e-9);
  EXPECT_LT(r.slew->projection_residual, 1e-5);  // the 20 system modes hold the slew's end state
  for (const FeControllerResult& c : r.controllers) {
    ASSERT_TRUE(c.fe_response.has_value());
    EXPECT_TRUE(c.four_dof_completed);
    if (c.controller.name == "report-eigop-10pct") {
      EXPECT_TRUE(c.fe_response->saturated);  // FE mode 3 grows: the motor ends at its limit
      EXPECT_FALSE(c.four_dof_saturated);     // on its own 4-DOF model it does not
    } else {
      EXPECT_TRUE(c.fe_response->completed());
      EXPECT_GT(c.fe_response->settling_time_s, 0.0);
      EXPECT_LE(c.fe_response->peak_torque_Nm, 30.0);
    }
  }
}

class FeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = antenna::testing::FreshTestFolder("fe-cli-");
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Runs a problem with `body` after the common head; returns the exit code.
  int Run(const std::string& body) {
    std::ofstream(dir_ / "p.yaml") << "name: t/fe\nkind: fe_modes\nfe_modes:\n" << body;
    const std::string cmd = std::string(ANTENNA_CLI) + " run " + (dir_ / "p.yaml").string() + " --out " +
                            (dir_ / "out").string() + " > " + (dir_ / "stdout").string() + " 2> " +
                            (dir_ / "stderr").string() + " < /dev/null";
    return WEXITSTATUS(std::system(cmd.c_str()));
  }
  std::string Stderr() {
    std::ifstream in(dir_ / "stderr");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  void ExpectBadInput(const std::string& body, const std::string& message) {
    EXPECT_EQ(Run(body), 2) << body;
    const std::string err = Stderr();
    EXPECT_NE(err.find(message), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << body;
  }
  fs::path dir_;
};

TEST_F(FeCli, BadInputIsOneLineAndExitCode2) {
  ExpectBadInput("  mesh: {elements: 0}\n", "p.yaml:4: fe_modes.mesh.elements: must be between 1 and 2000");
  ExpectBadInput("  mesh: {elements: 4096}\n", "fe_modes.mesh.elements: must be between 1 and 2000");
  ExpectBadInput("  mesh: {elements: -5}\n", "fe_modes.mesh.elements: must be between 1 and 2000");
  ExpectBadInput("  mesh: {elements: 10}\n  modes: 20\n",
                 "fe_modes.modes: modes + convergence_modes = 30 but the model on 10 elements has 22 coordinates");
  // The free gimbal has a rigid-body mode at omega^2 = 0.
  ExpectBadInput("  mesh: {elements: 20}\n  modes: 8\n  shift_rad2_per_s2: 0\n",
                 "p.yaml:6: fe_modes.shift_rad2_per_s2: the shift 0 rad^2/s^2 is an eigenvalue of the FE model");
  ExpectBadInput("  controllers:\n    - {name: a, designed_on: consistent, units: report, values: [1, 2, 3]}\n",
                 "fe_modes.controllers[0].values");
  ExpectBadInput("  controllers:\n    - {name: a, designed_on: consistent, units: report, values: [5, 0, 0, 0, "
                 "0, 0, 0, 50]}\n",
                 "fe_modes.controllers[0].values");
  ExpectBadInput("  structural_damping_ratio: 0.5\n", "fe_modes.structural_damping_ratio: must be in [0, 0.2]");
}

TEST_F(FeCli, AnUnconvergedEigenSolutionIsAFailedResult) {
  // No Ritz value meets a relative tolerance of 1e-300 in one restart.
  EXPECT_EQ(Run("  mesh: {elements: 40}\n  modes: 12\n  max_iterations: 1\n  tolerance: 1.0e-300\n"), 3);
  const std::string err = Stderr();
  EXPECT_NE(err.find("the FE eigen-solution ended with not_converged"), std::string::npos) << err;
  std::ifstream in(dir_ / "out" / "summary.json");
  const std::string summary(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(summary.find("\"success\": false"), std::string::npos) << summary;
}

TEST_F(FeCli, GoodInputWritesTheTables) {
  EXPECT_EQ(Run("  mesh: {elements: 40}\n  modes: 12\n  controllers:\n    - {name: a, designed_on: consistent, "
                "units: report, values: [-0.0296, 0.0231, 0.002, -0.0027, 0.0109, -0.0189, 0.0022, 0.0020]}\n"),
            0)
      << Stderr();
  const auto lines = [&](const char* file) {
    std::ifstream in(dir_ / "out" / file);
    std::vector<std::string> all;
    for (std::string line; std::getline(in, line);) all.push_back(line);
    return all;
  };
  // One row per mode: the FE frequencies rise from the rigid mode, the
  // first flexible one within 3 % of the consistent model's (0.8829 rad/s).
  const std::vector<std::string> frequencies = lines("frequencies.csv");
  ASSERT_EQ(frequencies.size(), 13u);
  EXPECT_EQ(frequencies[0], "mode,fe_rad_s,consistent_rad_s,report_1992_rad_s");
  std::ifstream summary_in(dir_ / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(summary_in);
  EXPECT_TRUE(s["success"].get<bool>());
  const std::vector<double> fe = s["frequencies"]["fe_rad_s"].get<std::vector<double>>();
  ASSERT_EQ(fe.size(), 12u);
  EXPECT_LT(std::abs(fe[0]), 1e-6);
  for (size_t i = 1; i < fe.size(); ++i) EXPECT_GT(fe[i], fe[i - 1]) << i;
  EXPECT_NEAR(fe[1], s["frequencies"]["consistent_rad_s"][1].get<double>(), 0.03 * fe[1]);
  EXPECT_EQ(frequencies[2].rfind("2,0.9015", 0), 0u) << frequencies[2];
  // The bare cantilever's published first two frequencies (1.294, 9.022
  // rad/s), and the fourth-order convergence of the cubic elements.
  const nlohmann::json& bare = s["cantilever"]["cases"][0];
  EXPECT_EQ(bare["tip_mass_kg"].get<double>(), 0.0);
  EXPECT_NEAR(bare["omega_rad_s"][0].get<double>(), 1.294, 1e-6);
  EXPECT_NEAR(bare["omega_rad_s"][1].get<double>(), 9.022, 1e-5);
  const std::vector<std::string> convergence = lines("cantilever_convergence.csv");
  ASSERT_EQ(convergence.size(), 9u);  // 2 .. 256 elements
  EXPECT_EQ(convergence[0], "elements,omega1_relative_error,omega2_relative_error");
  for (const auto& c : s["cantilever"]["convergence"]) {
    if (!c.contains("omega1_observed_order") || c["elements"].get<int>() > 64) continue;
    EXPECT_NEAR(c["omega1_observed_order"].get<double>(), 4.0, 0.15) << c.dump();
    EXPECT_NEAR(c["omega2_observed_order"].get<double>(), 4.0, 0.4) << c.dump();
  }
  // The shapes at the 41 nodes, the first 8 modes; the closed loop of
  // controller a: the 8 design and 16 residual eigenvalues.
  const std::vector<std::string> shapes = lines("mode_shapes.csv");
  ASSERT_EQ(shapes.size(), 42u);
  EXPECT_EQ(shapes[0], "x_over_L,mode1,mode2,mode3,mode4,mode5,mode6,mode7,mode8");
  EXPECT_EQ(shapes[1], "0,0,0,0,0,0,0,0,0");
  const std::vector<std::string> loop = lines("closed_loop.csv");
  ASSERT_EQ(loop.size(), 25u);
  int design = 0, residual = 0;
  for (size_t i = 1; i < loop.size(); ++i) {
    EXPECT_EQ(loop[i].rfind("a," + std::to_string(i - 1) + ",", 0), 0u) << loop[i];
    design += loop[i].find(",design,") != std::string::npos;
    residual += loop[i].find(",residual,") != std::string::npos;
  }
  EXPECT_EQ(design, 8);
  EXPECT_EQ(residual, 16);
  ASSERT_EQ(s["controllers"].size(), 1u);
  EXPECT_EQ(s["controllers"][0]["name"], "a");
}

}  // namespace
}  // namespace antenna
