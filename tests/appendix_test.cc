// Appendices B and C: the Shuttle's rotation and the accelerometer transform.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "jobs/maneuver_job.h"
#include "sim/appendix_checks.h"

namespace antenna {
namespace {

TEST(AppendixB, PrintedInputsGiveThePrintedRotation) {
  // lambda1 = 1.867e6, th1^ = 212 urad, T = 10.8 s, I_yy = 8.9134e6: 131 urad
  // printed, to one unit of its last digit.
  EXPECT_NEAR(ShuttleRotationAmplitude(1.867e6, 212e-6, 10.8, 8.9134e6), 131e-6, 1e-6);
}

TEST(AppendixB, OscillationOfASineIsItsAmplitudeAndPeriod) {
  std::vector<double> t, x;
  for (int i = 0; i <= 20000; ++i) {
    t.push_back(0.01 * i);
    x.push_back(3e-4 * std::sin(2 * std::numbers::pi * t.back() / 12.8 + 0.3));
  }
  const Oscillation o = OscillationAfter(t, x, 50.0);
  EXPECT_NEAR(o.amplitude, 3e-4, 3e-4 * 1e-5);  // sampled at 0.01 s: the peak within 3e-6 relative
  EXPECT_NEAR(o.period_s, 12.8, 1e-6);          // linear interpolation of crossings on a fine grid
  EXPECT_EQ(o.upward_crossings, 12);
}

TEST(AppendixC, AccelerometersGiveBackTheMastAccelerations) {
  // On the report's maneuver the transform's small-angle error is of the
  // order th^2 ~ 1e-7 relative; 1e-6 fails on a wrong sign or length.
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  ManeuverJobInput in;
  in.free_time_s = 20.0;
  in.output_points = 401;
  const ManeuverJobResult r = RunManeuverJob(model, in);
  const AccelerometerCheck& a = r.accelerometers;
  ASSERT_GT(a.max_theta1dd_rad_s2, 0.0);
  EXPECT_LT(a.max_theta1dd_error_rad_s2, 1e-6 * a.max_theta1dd_rad_s2);
  EXPECT_LT(a.max_theta2dd_error_rad_s2, 1e-6 * a.max_theta2dd_rad_s2);
  // The crossover point of section 2.2.
  EXPECT_NEAR(r.sensors.crossover_m / 60.693, 0.9029, 1e-4);
}

}  // namespace
}  // namespace antenna
