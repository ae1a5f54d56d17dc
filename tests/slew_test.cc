// Slew profiles and the time to quiet (jobs/slew_job.h, sim/input_shaping.h).

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "kinds/problem.h"
#include "jobs/slew_design_job.h"
#include "jobs/slew_job.h"
#include "sim/input_shaping.h"
#include "test_folder.h"

namespace antenna {
namespace {

namespace fs = std::filesystem;

const AntennaModel& Report() {
  static const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  return model;
}

std::vector<TorqueProfile> EveryProfile(double inertia) {
  const double w[3] = {0.4903, 1.4172, 9.9362};
  std::vector<TorqueProfile> out;
  const TorqueProfile bb = BangBangProfile(30.0, inertia, std::numbers::pi / 2);
  out.push_back(bb);
  out.push_back(CoastProfile(30.0, inertia, std::numbers::pi / 2, 6.4));
  for (ShaperKind kind : {ShaperKind::kZv, ShaperKind::kZvd, ShaperKind::kEi}) {
    Shaper s{{0.0}, {1.0}};
    for (double omega : w) s = Convolve(s, MakeShaper(kind, omega));
    out.push_back(ShapeProfile(bb, s));
  }
  out.push_back(SymmetricSwitchProfile(30.0, inertia, std::numbers::pi / 2, {0.3, 0.35}));
  out.push_back(SymmetricSwitchProfile(30.0, inertia, std::numbers::pi / 2, {0.1, 0.2, 0.45}));
  return out;
}

TEST(SlewProfile, ShapedTorqueNeverExceedsTheLimit) {
  for (const TorqueProfile& p : EveryProfile(Report().RigidAntennaInertia())) {
    std::string error;
    ASSERT_TRUE(p.IsValid(&error)) << error;
    for (double u : p.torques_Nm) EXPECT_LE(std::abs(u), 30.0 * (1.0 + 1e-12));
  }
}

TEST(SlewProfile, RigidBodyPartEndsAtNinetyDegreesAtRest) {
  const double inertia = Report().RigidAntennaInertia();
  for (const TorqueProfile& p : EveryProfile(inertia)) {
    const RigidPitch end = RigidPitchAt(p, inertia, p.end_time_s());
    // Closed-form segments: rounding of sums of a few products.
    EXPECT_NEAR(end.angle_rad, std::numbers::pi / 2, 1e-12);
    EXPECT_NEAR(end.rate_rad_s, 0.0, 1e-14);
  }
}

TEST(SlewProfile, ZeroCoastIsTheBangBang) {
  const double inertia = Report().RigidAntennaInertia();
  const TorqueProfile bb = BangBangProfile(30.0, inertia, std::numbers::pi / 2);
  const TorqueProfile coast = CoastProfile(30.0, inertia, std::numbers::pi / 2, 0.0);
  EXPECT_EQ(coast.switch_times_s, bb.switch_times_s);
  EXPECT_EQ(coast.torques_Nm, bb.torques_Nm);
  SlewJobInput a, b;
  a.profile = SlewProfileKind::kBangBang;
  b.profile = SlewProfileKind::kCoast;
  b.coast_s = 0.0;
  a.horizon_s = b.horizon_s = 200.0;
  a.output_points = b.output_points = 201;
  const SlewJobResult ra = RunSlewJob(Report(), a), rb = RunSlewJob(Report(), b);
  EXPECT_EQ(ra.simulation.integration.x.back(), rb.simulation.integration.x.back());
}

TEST(SlewProfile, SymmetricSwitchesWithoutFractionsAreTheBangBangAndAntisymmetric) {
  const double inertia = Report().RigidAntennaInertia();
  const TorqueProfile bb = BangBangProfile(30.0, inertia, std::numbers::pi / 2);
  const TorqueProfile s0 = SymmetricSwitchProfile(30.0, inertia, std::numbers::pi / 2, {});
  ASSERT_EQ(s0.switch_times_s.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s0.switch_times_s[i], bb.switch_times_s[i], 1e-12 * bb.end_time_s());
  EXPECT_EQ(s0.torques_Nm, bb.torques_Nm);
  EXPECT_DOUBLE_EQ(SymmetricSwitchAngleFactor({}), 0.25);
  // u(T - t) = -u(t) at points inside the segments.
  const TorqueProfile p = SymmetricSwitchProfile(30.0, inertia, std::numbers::pi / 2, {0.1, 0.2, 0.45});
  const double total = p.end_time_s();
  for (double f : {0.05, 0.15, 0.3, 0.47}) EXPECT_EQ(p.TorqueAt(f * total), -p.TorqueAt((1 - f) * total));
  // Backwards or unordered fractions are refused.
  EXPECT_THROW(SymmetricSwitchProfile(30.0, inertia, 1.0, {0.02}), std::invalid_argument);
  EXPECT_THROW(SymmetricSwitchProfile(30.0, inertia, 1.0, {0.3, 0.2}), std::invalid_argument);
}

TEST(SlewProfile, MiddleShiftGivesTheRigidRateItIsMeantTo) {
  // 2 M0 shift / I_A at the end, and the angle changes by M0 shift T / I_A
  // (to first order in the shift).
  const double inertia = Report().RigidAntennaInertia(), shift = 0.02;
  const TorqueProfile p = SymmetricSwitchProfile(30.0, inertia, std::numbers::pi / 2, {0.3, 0.35}, shift);
  const RigidPitch end = RigidPitchAt(p, inertia, p.end_time_s());
  EXPECT_NEAR(end.rate_rad_s, 2 * 30.0 * shift / inertia, 1e-15);
  EXPECT_NEAR(end.angle_rad - std::numbers::pi / 2, 30.0 * shift * p.end_time_s() / inertia,
              30.0 * shift * shift / inertia + 1e-14);
}

TEST(SlewProfile, ShapersCancelTheirModeAsDesigned) {
  const double omega = 1.4172;
  EXPECT_LT(ResidualVibration(MakeShaper(ShaperKind::kZv, omega), omega), 1e-15);
  EXPECT_LT(ResidualVibration(MakeShaper(ShaperKind::kZvd, omega), omega), 1e-15);
  // ZVD is flat at its mode: V grows as the error squared (ZV: linearly).
  const double e = 1e-3;
  EXPECT_LT(ResidualVibration(MakeShaper(ShaperKind::kZvd, omega), omega * (1 + e)), 10 * e * e);
  EXPECT_GT(ResidualVibration(MakeShaper(ShaperKind::kZv, omega), omega * (1 + e)), 0.1 * e);
  // EI leaves exactly its tolerance at the mode.
  EXPECT_NEAR(ResidualVibration(MakeShaper(ShaperKind::kEi, omega, 0.05), omega), 0.05, 1e-15);
}

TEST(SlewJob, TimeToQuietIsTheLastEntryIntoTheBand) {
  const std::vector<double> t{0, 1, 2, 3, 4, 5}, e{5, 0.5, 2, 0.5, -0.9, 0.1};
  EXPECT_EQ(TimeToQuiet(t, e, 1.0), 3.0);
  EXPECT_FALSE(TimeToQuiet(t, {0, 0, 0, 0, 0, 2}, 1.0).has_value());
}

TEST(SlewJob, TighterToleranceGivesTheSameTimeToQuietWithinOneOutputStep) {
  SlewJobInput in;
  in.profile = SlewProfileKind::kShaped;
  in.shaper = ShaperKind::kZvd;
  Vector8d g;
  g << -0.009071598235, 0.003599949397, 0.001999999924, -0.0002300754357, -0.06405947288, 0.01989164241,
      0.002753537045, 0.001555425665;
  in.gains_si = g * Report().normalization_kgm2();
  const SlewJobResult loose = RunSlewJob(Report(), in);
  in.integrator.relative_tolerance = 1e-13;
  in.integrator.absolute_tolerance = 1e-15;
  const SlewJobResult tight = RunSlewJob(Report(), in);
  ASSERT_TRUE(loose.time_to_quiet_s && tight.time_to_quiet_s);
  const double step = in.horizon_s / (in.output_points - 1);
  EXPECT_LE(std::abs(*loose.time_to_quiet_s - *tight.time_to_quiet_s), step + 1e-9);
  EXPECT_LE(loose.peak_torque_Nm, 30.0);
}

// The ZVD-shaped bang-bang with the final-angle and rate correction
// (slew_design with no switches): the design's own window check and the
// verification agree, it is quiet before its slew ends on report-1992, and a
// tighter tolerance re-simulation of the designed profile gives the same
// time to quiet within one output step.
TEST(SlewDesign, CorrectedZvdIsQuietAtItsEndAndStableUnderATighterTolerance) {
  SlewDesignJobInput in;
  Vector8d g;
  g << -0.009071598235, 0.003599949397, 0.001999999924, -0.0002300754357, -0.06405947288, 0.01989164241,
      0.002753537045, 0.001555425665;
  in.slew.gains_si = g * Report().normalization_kgm2();
  in.slew.shaper = ShaperKind::kZvd;
  in.slew.shaped_modes = {1, 2, 3};
  in.design.switches = 0;
  in.design.starts = 1;
  in.design.margin = 1.0;
  const SlewDesignJobResult r = RunSlewDesignJob(Report(), in);
  ASSERT_TRUE(r.converged);
  ASSERT_TRUE(r.verification && r.verification->time_to_quiet_s);
  const SlewDesignStart& best = r.design.starts[r.design.best_start];
  EXPECT_LE(best.max_pointing_error_rad, in.slew.band_rad);
  EXPECT_LE(*r.verification->time_to_quiet_s, r.verification->slew_end_s);  // quiet by the slew's end
  EXPECT_LE(r.verification->peak_torque_Nm, 30.0 * (1 + 1e-12));
  // The corrections are small: a trim of a few hundred urad, a shift of ms.
  EXPECT_LT(std::abs(best.angle_trim_rad), 1e-3);
  EXPECT_LT(std::abs(best.middle_shift_s), 0.1);
  // The correction's purpose, checked on the nonlinear model without
  // damping: at the slew's end the rigid mode eta0 = th3 + (M31 th1 + M32 th2
  // + M34 th4) / M33 is at 90 deg and at rest (its profile's rigid-body
  // part is not: it carries the trim and the shift's rate).
  {
    SlewJobInput open_loop = *r.best_input;
    open_loop.gains_si.reset();
    open_loop.stiffness_scalings.clear();
    open_loop.horizon_s = r.verification->slew_end_s + 1e-3;
    open_loop.output_points = 2;
    SlewJobResult end;
    BuildSlewProfile(Report(), open_loop, &end);
    SimulateSlew(Report(), open_loop, &end);
    const State& x = end.simulation.integration.x.back();
    const Eigen::Matrix4d m = Report().MassMatrix(Eigen::Vector4d(x[0], x[1], x[2], x[3]));
    const double eta0 = x[2] + (m(2, 0) * x[0] + m(2, 1) * x[1] + m(2, 3) * x[3]) / m(2, 2);
    const double rate = x[6] + (m(2, 0) * x[4] + m(2, 1) * x[5] + m(2, 3) * x[7]) / m(2, 2);
    // The uncorrected ZVD slew ends 216 urad past the angle and drifting; five
    // passes of a linear correction leave rounding of the integration.
    EXPECT_NEAR(eta0, std::numbers::pi / 2, 1e-7);
    EXPECT_NEAR(rate, 0.0, 1e-8);
    std::printf("corrected ZVD: eta0 - 90 deg = %.3g rad, rate %.3g rad/s at the slew's end\n",
                eta0 - std::numbers::pi / 2, rate);
  }
  SlewJobInput tight = *r.best_input;
  tight.integrator.relative_tolerance = 1e-13;
  tight.integrator.absolute_tolerance = 1e-15;
  const SlewJobResult t = RunSlewJob(Report(), tight);
  ASSERT_TRUE(t.time_to_quiet_s);
  const double step = tight.horizon_s / (tight.output_points - 1);
  EXPECT_LE(std::abs(*t.time_to_quiet_s - *r.verification->time_to_quiet_s), step + 1e-9);
}

// Starts are independent of the thread count (two starts of a multi-switch
// design, one thread against two; the evaluation cap keeps it short).
TEST(SlewDesign, ResultDoesNotDependOnTheThreadCount) {
  SlewDesignJobInput in;
  in.slew.horizon_s = 300.0;
  in.slew.output_points = 3001;
  in.design.switches = 2;
  in.design.starts = 2;
  in.design.max_evaluations = 12;
  in.design.window_s = 20.0;
  in.design.threads = 1;
  const SlewDesignResult one = DesignSymmetricSlew(Report(), in.slew, in.design);
  in.design.threads = 2;
  const SlewDesignResult two = DesignSymmetricSlew(Report(), in.slew, in.design);
  ASSERT_EQ(one.starts.size(), two.starts.size());
  for (size_t s = 0; s < one.starts.size(); ++s) {
    EXPECT_EQ(one.starts[s].fractions, two.starts[s].fractions);
    EXPECT_EQ(one.starts[s].max_pointing_error_rad, two.starts[s].max_pointing_error_rad);
    EXPECT_EQ(one.starts[s].evaluations, two.starts[s].evaluations);
  }
}

int RunCli(const fs::path& dir, const std::string& body, const std::string& kind = "slew") {
  std::ofstream(dir / "p.yaml") << "name: t/slew\nkind: " << kind << "\nvariant: report-1992\nslew:\n" << body;
  const std::string cmd = std::string(ANTENNA_CLI) + " run " + (dir / "p.yaml").string() + " --out " +
                          (dir / "out").string() + " > " + (dir / "stdout").string() + " 2> " +
                          (dir / "stderr").string() + " < /dev/null";
  return WEXITSTATUS(std::system(cmd.c_str()));
}

TEST(SlewJob, BadInputIsOneLineAndExitCode2) {
  // Each bad input and its one line on stderr (after "<file>:"): the line
  // of the key, the key, what is wrong.
  struct Case {
    const char* body;  // "design_kind" first: a slew_design problem
    const char* message;
  };
  const fs::path dir = antenna::testing::FreshTestFolder("slew-cli-");
  for (const Case& c : std::vector<Case>{
           {"  profile: {type: bang_coast_bang, coast_s: -1}\n",
            "5: slew.profile.coast_s: must be in [0, 1e4] s (found -1)"},
           {"  profile: {type: shaped, shaper: zv, modes: [7]}\n",
            "5: slew.profile.modes: each must be between 1 and 4 (found [7])"},
           {"  profile: {type: shaped, shaper: zv, modes: [3]}\n  horizon_s: 100\n",
            "6: slew.horizon_s: the slew itself lasts 146.579171 s, longer than the horizon (found 100)"},
           {"  profile: {type: bang_bang, shaper: zv}\n",
            "5: slew.profile.shaper: only a shaped or a symmetric_switches profile with a shaper has it"},
           {"  damping: {units: report, values: [1, 2]}\n",
            "5: slew.damping.values: expected 8 numbers (gains on th1..th4, th1'..th4'), got 2"},
           {"  band_urad: 0\n", "5: slew.band_urad: must be in (0, 1e6] urad (found 0)"},
           {"  profile: {type: symmetric_switches, fractions: [0.3, 0.2]}\n",
            "5: slew.profile.fractions: must be strictly increasing inside (0, 0.5) (found [0.3, 0.2])"},
           {"  profile: {type: symmetric_switches, fractions: [0.02]}\n",
            "5: slew.profile.fractions: these switches turn the antenna backwards (found [0.02])"},
           {"  profile: {type: symmetric_switches, middle_shift_s: 11}\n",
            "5: slew.profile.middle_shift_s: must be within +-10 s (found 11)"},
           {"  profile: {type: bang_bang, angle_trim_urad: 5}\n",
            "5: slew.profile.angle_trim_urad: only a symmetric_switches profile has it"},
           {"  stiffness_scalings: [0.8, 20]\n", "5: slew.stiffness_scalings: each must be in [0.1, 10] (found [0.8, 20])"},
           {"  profile: {type: shaped, shaper: [zvd, zv], modes: [1]}\n",
            "5: slew.profile.shaper: a list of shapers needs one per entry of modes (found [zvd, zv])"},
           {"  profile: {type: shaped, shaper: [zvd, zq], modes: [1, 2]}\n",
            "5: slew.profile.shaper: 'zq' is not one of: zv, zvd, ei"},
           {"  profile: {type: shaped, shaper: [zvd]}\n",
            "5: slew.profile.shaper: a list of shapers needs the list of modes they act on"},
           {"design_kind  profile: {type: bang_bang}\n", "5: slew.profile: the design finds the profile"},
           {"design_kind  band_urad: 10\ndesign:\n  switches: 9\n", "7: design.switches: must be between 0 and 8 (found 9)"},
           {"design_kind  band_urad: 10\ndesign:\n  margin: 0\n", "7: design.margin: must be in (0, 1] (found 0)"},
           {"design_kind  band_urad: 10\ndesign:\n  modes: [1]\n", "7: design.modes: only with a shaper"},
           {"design_kind  band_urad: 10\ndesign:\n  damping_candidates:\n"
            "    - {name: a, units: report, values: [0, 0, 0, 0, 0, 0, 0, 0]}\n"
            "    - {name: a, units: report, values: [0, 0, 0, 0, 0, 0, 0, 0]}\n",
            "7: design.damping_candidates: the name 'a' twice"},
           {"design_kind  damping: {units: report, values: [0, 0, 0, 0, 0, 0, 0, 0]}\ndesign:\n"
            "  damping_candidates:\n    - {name: a, units: report, values: [0, 0, 0, 0, 0, 0, 0, 0]}\n",
            "7: design.damping_candidates: give either slew.damping or the candidates"}}) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string text = c.body;
    std::string kind = "slew";
    if (text.rfind("design_kind", 0) == 0) {
      text = text.substr(11);
      kind = "slew_design";
    }
    EXPECT_EQ(RunCli(dir, text, kind), 2) << c.body;
    std::ifstream in(dir / "stderr");
    const std::string err(std::istreambuf_iterator<char>(in), {});
    EXPECT_EQ(err, (dir / "p.yaml").string() + ":" + c.message + "\n") << c.body;
    EXPECT_FALSE(fs::exists(dir / "out")) << c.body;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace antenna
