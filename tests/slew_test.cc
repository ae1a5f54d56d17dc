// Slew profiles and the time to quiet (jobs/slew_job.h, sim/input_shaping.h).

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "io/problem.h"
#include "jobs/slew_job.h"
#include "sim/input_shaping.h"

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

int RunCli(const fs::path& dir, const std::string& body) {
  std::ofstream(dir / "p.yaml") << "name: t/slew\nkind: slew\nvariant: report-1992\nslew:\n" << body;
  const std::string cmd = std::string(ANTENNA_CLI) + " run " + (dir / "p.yaml").string() + " --out " +
                          (dir / "out").string() + " > " + (dir / "stdout").string() + " 2> " +
                          (dir / "stderr").string() + " < /dev/null";
  return WEXITSTATUS(std::system(cmd.c_str()));
}

TEST(SlewJob, BadInputIsOneLineAndExitCode2) {
  const fs::path dir = fs::temp_directory_path() / "antenna-slew-cli";
  for (const char* body : {"  profile: {type: bang_coast_bang, coast_s: -1}\n",
                           "  profile: {type: shaped, shaper: zv, modes: [7]}\n",
                           "  profile: {type: shaped, shaper: zv, modes: [3]}\n  horizon_s: 100\n",
                           "  profile: {type: bang_bang, shaper: zv}\n",
                           "  damping: {units: report, values: [1, 2]}\n",
                           "  band_urad: 0\n"}) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    EXPECT_EQ(RunCli(dir, body), 2) << body;
    std::ifstream in(dir / "stderr");
    const std::string err(std::istreambuf_iterator<char>(in), {});
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << body << err;
    EXPECT_NE(err.find("p.yaml"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "out")) << body;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace antenna
