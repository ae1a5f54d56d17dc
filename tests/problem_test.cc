// Problem files: strict loading, one-line errors naming file, line and key.

#include "kinds/problem.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/yaml_reader.h"
#include "drivers/run_job.h"
#include "test_folder.h"

namespace antenna {
namespace {

namespace fs = std::filesystem;

class ProblemFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = antenna::testing::FreshTestFolder("problem-test-");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& text) {
    const fs::path file = dir_ / "problem.yaml";
    std::ofstream(file) << text;
    return file.string();
  }

  // The error of loading (and running) `text`; fails the test if none.
  std::string ErrorOf(const std::string& text) {
    const std::string file = Write(text);
    try {
      RunProblem(LoadProblem(file));
    } catch (const ProblemError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
      EXPECT_EQ(message.rfind(file + ":", 0), 0u) << "does not start with the file: " << message;
      return message;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return "";
  }

  fs::path dir_;
};

TEST_F(ProblemFileTest, UnknownTopLevelKey) {
  const std::string e = ErrorOf("kind: modes\ncolour: red\n");
  EXPECT_NE(e.find(":2: colour: unknown key"), std::string::npos) << e;
}

TEST_F(ProblemFileTest, UnknownNestedKey) {
  const std::string e = ErrorOf("kind: modes\nmodel:\n  mast:\n    lenght_m: 60\n");
  EXPECT_NE(e.find(":4: model.mast.lenght_m: unknown key"), std::string::npos) << e;
}

TEST_F(ProblemFileTest, MissingKey) {
  const std::string e = ErrorOf("name: x\nvariant: consistent\n");
  EXPECT_NE(e.find("kind: missing required key"), std::string::npos) << e;
}

TEST_F(ProblemFileTest, WrongType) {
  const std::string e = ErrorOf("kind: modes\nmodel:\n  mast:\n    length_m: long\n");
  EXPECT_NE(e.find(":4: model.mast.length_m: expected a finite number, found 'long'"), std::string::npos)
      << e;
  const std::string e2 = ErrorOf("kind: modes\nmodel:\n  mast: 3\n");
  EXPECT_NE(e2.find("model.mast: expected a map"), std::string::npos) << e2;
}

TEST_F(ProblemFileTest, NonPositiveMass) {
  const std::string e = ErrorOf("kind: modes\nmodel:\n  antenna:\n    dish_mass_kg: -5\n");
  EXPECT_NE(e.find(":4: model.antenna.dish_mass_kg: must be in [0.01, 1e+07] kg, got -5"), std::string::npos)
      << e;
}

TEST_F(ProblemFileTest, NonPositiveLength) {
  const std::string e = ErrorOf("kind: modes\nmodel:\n  antenna:\n    boom_length_m: 0\n");
  EXPECT_NE(e.find("model.antenna.boom_length_m: must be in [0.01, 10000] m, got 0"), std::string::npos) << e;
}

TEST_F(ProblemFileTest, NegativeGimbalDamping) {
  const std::string e = ErrorOf("kind: modes\nmodel:\n  gimbal:\n    damping_Nms_per_rad: -1\n");
  EXPECT_NE(e.find("model.gimbal.damping_Nms_per_rad: must be in [0, 1e+10] Nm s/rad"), std::string::npos)
      << e;
}

TEST_F(ProblemFileTest, SingularMassMatrix) {
  const std::string e = ErrorOf(
      "kind: modes\nvariant: report-1992\nmodel:\n  antenna:\n    boom_length_m: 0.01\n"
      "    boom_mass_kg: 1.0e6\n");
  EXPECT_NE(e.find(":3: model: mass matrix is not positive definite"), std::string::npos) << e;
}

TEST_F(ProblemFileTest, UnknownVariantAndKind) {
  EXPECT_NE(ErrorOf("kind: modes\nvariant: report-1993\n").find("variant: 'report-1993' is not one of"),
            std::string::npos);
  EXPECT_NE(ErrorOf("kind: simulate-all\n").find("kind: 'simulate-all' is not one of"),
            std::string::npos);
}

TEST_F(ProblemFileTest, SectionOfAnotherJobKindIsUnknown) {
  EXPECT_NE(ErrorOf("kind: modes\nidentify: {}\n").find("identify: unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf("kind: identify\nvariant: consistent\n").find("variant: the identify job does not use the 4-DOF model"),
            std::string::npos);
}

TEST_F(ProblemFileTest, YamlSyntaxError) {
  const std::string e = ErrorOf("kind: modes\nmodel: [unclosed\n");
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST_F(ProblemFileTest, PublishedRowsNeedAReasonForNoCheck) {
  const std::string e = ErrorOf(
      "kind: modes\npublished:\n  - {quantity: q, path: /modes/0/omega_rad_s, printed: '1.0', "
      "check: false}\n");
  EXPECT_NE(e.find("published[0].why"), std::string::npos) << e;
}

TEST_F(ProblemFileTest, IdentificationTargetsAreChecked) {
  const std::string e = ErrorOf(
      "kind: identify\nidentify:\n  targets:\n    omega1_rad_s: 7.0\n    omega2_rad_s: 0.9\n"
      "    crossover_x_over_L: 0.9\n");
  EXPECT_NE(e.find("identify.targets.omega2_rad_s: must be above omega1_rad_s"), std::string::npos)
      << e;
}

TEST_F(ProblemFileTest, NegativeTolerance) {
  const std::string e = ErrorOf(
      "kind: maneuver\nmaneuver:\n  profile: {type: bang_bang}\nintegrator:\n  rtol: -1e-9\n");
  EXPECT_NE(e.find(":5: integrator.rtol: must be in [1e-15, 1)"), std::string::npos) << e;
}

TEST_F(ProblemFileTest, SwitchTimesOutOfOrder) {
  const std::string e = ErrorOf(
      "kind: maneuver\nmaneuver:\n  profile:\n    type: bang_coast_bang\n    switch_off_s: 50\n"
      "    switch_on_s: 20\n");
  EXPECT_NE(e.find("maneuver.profile.switch_on_s: switch times out of order"), std::string::npos) << e;
  const std::string e2 = ErrorOf(
      "kind: maneuver\nmaneuver:\n  profile:\n    type: piecewise\n    segments:\n"
      "      - {until_s: 10, torque_Nm: 30}\n      - {until_s: 5, torque_Nm: -30}\n");
  EXPECT_NE(e2.find("maneuver.profile.segments[1].until_s: switch times out of order"),
            std::string::npos) << e2;
}

TEST_F(ProblemFileTest, GainVectorOfTheWrongLength) {
  const std::string e = ErrorOf(
      "kind: response\nresponse:\n  initial_state: [0, 0, 0, 0, 0, 0, 0.01, 0]\n  gains:\n    units: report\n    values: [1, 2, 3]\n");
  EXPECT_NE(e.find(":6: response.gains.values: expected 8 numbers (gains"), std::string::npos) << e;
}

TEST_F(ProblemFileTest, NonPositiveHorizon) {
  const std::string e = ErrorOf("kind: response\nresponse:\n  initial_state: [0, 0, 0, 0, 0, 0, 0.01, 0]\n  horizon_s: 0\n");
  EXPECT_NE(e.find(":4: response.horizon_s: must be in [0.01, 1e5] s"), std::string::npos) << e;
}

TEST_F(ProblemFileTest, InitialStateOfTheWrongLength) {
  const std::string e = ErrorOf("kind: response\nresponse:\n  initial_state: [0, 0]\n");
  EXPECT_NE(e.find("response.initial_state: expected 8 numbers"), std::string::npos) << e;
}

TEST_F(ProblemFileTest, UnknownIntegrator) {
  const std::string e = ErrorOf(
      "kind: maneuver\nmaneuver:\n  profile: {type: bang_bang}\nintegrator: {method: euler}\n");
  EXPECT_NE(e.find("integrator.method: 'euler' is not one of"), std::string::npos) << e;
}

TEST_F(ProblemFileTest, UnknownDesignAlgorithm) {
  const std::string e = ErrorOf(
      "kind: design\ndesign:\n  method: max_decay\n  solver: LD_MAGIC\n");
  EXPECT_NE(e.find(":4: design.solver: unknown algorithm 'LD_MAGIC'"), std::string::npos) << e;
}

TEST_F(ProblemFileTest, TargetDampingRatioOutsideZeroOne) {
  const std::string e = ErrorOf("kind: design\ndesign:\n  method: eigop\n  damping_ratio: 1.5\n");
  EXPECT_NE(e.find("design.damping_ratio: a target damping ratio must be in (0, 1)"), std::string::npos) << e;
  const std::string e2 = ErrorOf(
      "kind: design\ndesign:\n  method: min_peak_torque\n  min_damping_ratio: 0\n");
  EXPECT_NE(e2.find("design.min_damping_ratio"), std::string::npos) << e2;
}

TEST_F(ProblemFileTest, WrongLengthDesignVectors) {
  const std::string e = ErrorOf(
      "kind: design\ndesign:\n  method: eigop\n  initial_gains: [0, 0, 0.002]\n");
  EXPECT_NE(e.find("design.initial_gains: expected 8 numbers (gains"), std::string::npos) << e;
}

TEST_F(ProblemFileTest, InfeasibleTorqueBound) {
  const std::string e = ErrorOf(
      "kind: design\ndesign:\n  method: max_decay\n  max_torque_Nm: -30\n");
  EXPECT_NE(e.find("design.max_torque_Nm: must be in [0.001, 1e4] Nm"), std::string::npos) << e;
}

TEST_F(ProblemFileTest, DefaultsAreTheReportsSystem) {
  const Problem p = LoadProblem(Write("kind: modes\n"));
  EXPECT_EQ(p.variant, ModelVariant::kConsistent);
  EXPECT_DOUBLE_EQ(std::get<ModesJobInput>(p.input).pitch_angle_rad, M_PI / 2);
  EXPECT_DOUBLE_EQ(p.system.mast.base_stiffness_Nm_per_rad, 1.867e6);
  EXPECT_DOUBLE_EQ(p.system.antenna.dish_stiffness_Nm_per_rad, 7.1442e4);
  EXPECT_EQ(p.name, "problem");
}

TEST(ParsePrinted, LastDigitUnits) {
  double v = 0, u = 0;
  ASSERT_TRUE(ParsePrinted("0.4903", &v, &u));
  EXPECT_DOUBLE_EQ(v, 0.4903);
  EXPECT_DOUBLE_EQ(u, 1e-4);
  ASSERT_TRUE(ParsePrinted("-0.748E-2", &v, &u));
  EXPECT_DOUBLE_EQ(v, -0.00748);
  EXPECT_NEAR(u, 1e-5, 1e-20);
  ASSERT_TRUE(ParsePrinted("1.867e6", &v, &u));
  EXPECT_NEAR(u, 1e3, 1e-9);
  ASSERT_TRUE(ParsePrinted("0.000E 0", &v, &u));
  EXPECT_NEAR(u, 1e-3, 1e-18);
  ASSERT_TRUE(ParsePrinted("12", &v, &u));
  EXPECT_DOUBLE_EQ(u, 1.0);
  EXPECT_FALSE(ParsePrinted("abc", &v, &u));
  EXPECT_FALSE(ParsePrinted("1.2.3", &v, &u));
}

}  // namespace
}  // namespace antenna
