#ifndef ANTENNA_JOBS_RESPONSE_JOB_H_
#define ANTENNA_JOBS_RESPONSE_JOB_H_

// Job "response": time response at a constant pitch angle (program IVPC,
// sections 4.4.1 and 5.5), open or closed loop, on the linearized or the
// nonlinear plant, with optional motor saturation.

#include <optional>
#include <string>
#include <vector>

#include "core/option_schema.h"
#include "analysis/settling.h"
#include "core/enum_names.h"
#include "design/closed_loop.h"
#include "model/antenna_model.h"
#include "sim/simulation.h"

namespace antenna {

/// Gains as a problem file gives them: the report's units (5.37) or SI.
enum class GainUnits { kReport, kSi };
inline constexpr EnumNames<GainUnits, 2> kGainUnitNames{{{
    {GainUnits::kReport, "report"},
    {GainUnits::kSi, "si"},
}}};

struct ResponseJobInput {
  enum class Plant { kLinear, kNonlinear } plant = Plant::kLinear;
  double pitch_angle_rad = 1.5707963267948966;
  State initial_deviation{};       ///< (th1, th2, th3 - alpha, th4, rates)
  double horizon_s = 120.0;
  int output_points = 1201;
  std::optional<Vector8d> gains_si;  ///< u = -k . z; unset: open loop
  /// A controller with states instead of gains_si (set by the design job,
  /// not from a problem file), its states from 0 at t = 0.
  std::optional<ControllerDynamics> controller;
  /// As a problem file gives them (response.gains); the kind converts them
  /// to gains_si with GainsInSi before the job runs.
  std::optional<Vector8d> gains;
  GainUnits gain_units = GainUnits::kSi;
  double saturation_Nm = std::numeric_limits<double>::infinity();
  IntegratorOptions integrator;

  /// Errors name the problem-file key (response.*, integrator.*) first.
  /// The gains' bound depends on the model: CheckGains.
  bool IsValid(std::string* error) const;
};
/// The scalar keys of `response:` (core/option_schema.h).
const OptionSchema<ResponseJobInput>& ResponseOptionSchema();

/// The gains in SI for `model`; false (with the reason) if any exceeds
/// kMaxGainReportUnits in report units, e.g. SI gains labelled report.
bool GainsInSi(const AntennaModel& model, const Vector8d& gains, GainUnits units, Vector8d* si,
               std::string* error);

struct ResponseJobResult {
  ModelVariant variant = ModelVariant::kConsistent;
  ResponseJobInput::Plant plant = ResponseJobInput::Plant::kLinear;
  double pitch_angle_rad = 0.0;
  SimulationResult simulation;     ///< states as deviations from (0, 0, alpha, 0)
  std::vector<double> dish_angle_rad;  ///< th2 + (th3 - alpha) + th4 (section 3.7)
  double peak_torque_Nm = 0.0;
  double peak_dish_angle_rad = 0.0;
  /// Time after which |dish angle| stays below 1 % of its peak; negative if
  /// it never settles within the horizon (or the run did not complete).
  double settling_time_s = -1.0;
  bool completed() const { return simulation.integration.completed(); }
  double final_energy_J = 0.0;
  bool saturated = false;
  double wall_time_s = 0.0;
};

ResponseJobResult RunResponseJob(const AntennaModel& model, const ResponseJobInput& input);

}  // namespace antenna

#endif  // ANTENNA_JOBS_RESPONSE_JOB_H_
