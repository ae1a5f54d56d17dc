#include "jobs/response_job.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "jobs/modes_job.h"
#include "jobs/maneuver_job.h"

#include "linear/linearization.h"

namespace antenna {

const OptionSchema<ResponseJobInput>& ResponseOptionSchema() {
  using O = ResponseJobInput;
  static const OptionSchema<O> schema = {
      NumberOption("horizon_s", &O::horizon_s, Closed(kMinSimulatedTimeS, kMaxSimulatedTimeS), "s", "the simulated time"),
      IntegerOption("output_points", &O::output_points, 2, kMaxOutputPoints, "samples of response.csv"),
  };
  return schema;
}

bool ResponseJobInput::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (!(std::abs(pitch_angle_rad) <= kMaxPitchAngleDeg * std::numbers::pi / 180.0)) {
    return fail("response.pitch_angle_deg: must be in [-360, 360] deg");
  }
  for (double v : initial_deviation) {
    if (!(std::abs(v) <= kMaxInitialStateMagnitude)) {
      return fail("response.initial_state: each entry must be in [-10, 10] rad or rad/s");
    }
  }
  std::string inner;
  if (!CheckOptions(ResponseOptionSchema(), *this, &inner)) return fail("response." + inner);
  if (!(saturation_Nm > 0.0)) return fail("response.saturation_Nm: must be positive");
  if (std::isfinite(saturation_Nm) && saturation_Nm > kMaxTorqueNm) return fail("response.saturation_Nm: must be at most 1e4 Nm");
  if (gains_si && !gains_si->allFinite()) return fail("response.gains.values: must be finite");
  if (controller && gains_si) return fail("response: a controller with states or gains, not both");
  if (controller && !controller->IsValid(&inner)) return fail("response." + inner);
  if (!integrator.IsValid(&inner)) return fail("integrator." + inner);
  return true;
}

bool GainsInSi(const AntennaModel& model, const Vector8d& gains, GainUnits units, Vector8d* si,
               std::string* error) {
  const double n = model.normalization_kgm2();
  const Vector8d report = units == GainUnits::kReport ? gains : Vector8d(gains / n);
  if (!gains.allFinite() || report.cwiseAbs().maxCoeff() > kMaxGainReportUnits) {
    if (error) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "a gain is %.10g in report units, above the bound %g (SI gains are m L^3 = %.4g "
                    "times larger: check units)",
                    report.cwiseAbs().maxCoeff(), kMaxGainReportUnits, n);
      *error = buf;
    }
    return false;
  }
  *si = n * report;
  return true;
}

ResponseJobResult RunResponseJob(const AntennaModel& model, const ResponseJobInput& in) {
  std::string error;
  if (!in.IsValid(&error)) throw std::invalid_argument(error);
  const auto start = std::chrono::steady_clock::now();
  ResponseJobResult r;
  r.variant = model.variant();
  r.plant = in.plant;
  r.pitch_angle_rad = in.pitch_angle_rad;
  MotorLaw motor;
  motor.saturation_Nm = in.saturation_Nm;
  if (in.gains_si) {
    motor.feedback = true;
    motor.gain_si = *in.gains_si;
  }
  if (in.controller) {
    motor.feedback = true;
    motor.controller = in.controller;
  }
  SimulationSetup setup;
  setup.t_end_s = in.horizon_s;
  setup.output_points = in.output_points;
  setup.integrator = in.integrator;
  setup.gimbal_rest_rad = in.pitch_angle_rad;
  if (in.plant == ResponseJobInput::Plant::kLinear) {
    setup.x0 = in.initial_deviation;
    r.simulation = SimulateLinear(Linearize(model, in.pitch_angle_rad), motor, setup);
  } else {
    motor.reference_pitch_rad = in.pitch_angle_rad;
    setup.x0 = in.initial_deviation;
    setup.x0[2] += in.pitch_angle_rad;
    r.simulation = SimulateNonlinear(model, motor, setup);
    for (State& x : r.simulation.integration.x) x[2] -= in.pitch_angle_rad;  // deviations
  }
  const IntegrationResult& traj = r.simulation.integration;
  for (size_t i = 0; i < traj.t.size(); ++i) {
    r.dish_angle_rad.push_back(traj.x[i][1] + traj.x[i][2] + traj.x[i][3]);
    r.peak_torque_Nm = std::max(r.peak_torque_Nm, std::abs(r.simulation.torque_Nm[i]));
    r.peak_dish_angle_rad = std::max(r.peak_dish_angle_rad, std::abs(r.dish_angle_rad.back()));
  }
  r.settling_time_s = traj.completed() && !traj.t.empty() ? SettlingTime(traj.t, r.dish_angle_rad, 0.01) : -1.0;
  r.final_energy_J = r.simulation.energy_J.empty() ? 0.0 : r.simulation.energy_J.back();
  r.saturated = r.simulation.saturated;
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace antenna
