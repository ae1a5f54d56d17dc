#ifndef ANTENNA_SIM_SLEW_H_
#define ANTENNA_SIM_SLEW_H_

// A slew on the nonlinear 4-DOF model: the profile (bang-bang, with a
// coast, input-shaped, symmetric switches), then optionally the motor's
// clipped state feedback, and the number a mission planner wants: the time
// to quiet, from the start of the slew until the dish points at the target
// within a band and stays there. What the slew job (jobs/slew_job.h) runs
// and the slew design (design/slew_design.h) optimises.

#include <optional>
#include <string>
#include <vector>

#include "analysis/settling.h"
#include "core/option_schema.h"
#include "core/enum_names.h"
#include "model/antenna_model.h"
#include "sim/input_shaping.h"
#include "sim/simulation.h"

namespace antenna {

enum class SlewProfileKind { kBangBang, kCoast, kShaped, kSymmetricSwitches };
inline constexpr EnumNames<SlewProfileKind, 4> kSlewProfileKindNames{{{
    {SlewProfileKind::kBangBang, "bang_bang"},
    {SlewProfileKind::kCoast, "bang_coast_bang"},
    {SlewProfileKind::kShaped, "shaped"},
    {SlewProfileKind::kSymmetricSwitches, "symmetric_switches"},
}}};

/// Bounds of a slew.
inline constexpr double kMaxSlewHorizonS = 1e4;
inline constexpr int kMaxShapedModes = 4;
inline constexpr int kMaxSwitchFractions = 8;    ///< symmetric_switches: s_i per half
inline constexpr double kMaxAngleTrimRad = 0.01;  ///< |angle_trim| <= 10 mrad
inline constexpr double kMaxMiddleShiftS = 10.0;  ///< |middle_shift_s| <= 10 s
inline constexpr int kMaxStiffnessScalings = 16;

struct SlewOptions {
  SlewProfileKind profile = SlewProfileKind::kBangBang;  ///< slew.profile.type
  double angle_rad = 1.5707963267948966;                 ///< slew.angle_deg (0, 360]
  double torque_Nm = 30.0;                               ///< slew.torque_Nm: the motor's limit
  /// bang_coast_bang: the coast [s]; unset: half the period of the lowest
  /// flexible mode at the final pitch, as section 3.7 proposes.
  std::optional<double> coast_s;
  /// shaped: the shaper, and the flexible modes it is designed on (1-based
  /// among the linearized model's oscillatory modes at the final pitch;
  /// default all), multi-mode by convolution.
  ShaperKind shaper = ShaperKind::kZvd;
  std::vector<int> shaped_modes;
  /// One shaper per entry of shaped_modes (slew.profile.shaper given as a
  /// list); empty: `shaper` for every mode.
  std::vector<ShaperKind> mode_shapers;
  double ei_tolerance = 0.05;  ///< the EI shaper's V, [0, 1)
  /// symmetric_switches (sim/torque_profile.h SymmetricSwitchProfile): the
  /// switch fractions s_1 < ... < s_k of the first half, in (0, 1/2), and
  /// the final-angle correction: the rigid profile is built for
  /// angle + angle_trim (the mast's motion during the slew moves the
  /// gimbal's rest angle; slew_design finds the trim), while the pointing
  /// error and the damping refer to the angle itself.
  std::vector<double> switch_fractions;
  double angle_trim_rad = 0.0;
  /// symmetric_switches: the middle switch at T/2 + middle_shift_s (the
  /// rate correction; |shift| < 10 s and inside the middle segments).
  double middle_shift_s = 0.0;
  /// The same profile and damping re-simulated with the mast's and the
  /// dish's springs (lambda1, lambda2, lambda4) scaled by each factor, as
  /// if the model's stiffness were that far off (slew.stiffness_scalings,
  /// each in [0.1, 10]).
  std::vector<double> stiffness_scalings;
  /// Damping after the slew (slew.damping, in SI: the job converts the
  /// problem file's units): u = -k.(x - x_ref) clipped at torque_Nm from the
  /// slew's end on. Unset: the motor is off.
  std::optional<Vector8d> gains_si;
  double band_rad = 10e-6;      ///< slew.band_urad: the pointing band
  double horizon_s = 600.0;     ///< slew.horizon_s, from the start of the slew
  int output_points = 6001;     ///< slew.output_points: the time to quiet's resolution
  IntegratorOptions integrator;

  /// Errors name the problem-file key (slew.*, integrator.*) first.
  bool IsValid(std::string* error) const;
};
/// The scalar keys of `slew:` in the file's units (core/option_schema.h);
/// angle_deg and band_urad, converted on reading, are checked by IsValid.
const OptionSchema<SlewOptions>& SlewOptionSchema();

/// One re-simulation of the profile on a model with scaled stiffness. A
/// case whose integration did not complete has its termination and message
/// and no values (none is invented from a partial trajectory).
struct SlewStiffnessCase {
  double scaling = 1.0;
  std::optional<double> time_to_quiet_s;
  std::optional<double> residual_vibration_energy_J;
  std::optional<double> peak_torque_Nm;
  IntegrationTermination termination = IntegrationTermination::kCompleted;
  std::string message;  ///< why it stopped, if not completed
  bool completed() const { return termination == IntegrationTermination::kCompleted; }
};

struct SlewResult {
  ModelVariant variant = ModelVariant::kConsistent;
  TorqueProfile profile;
  double slew_end_s = 0.0;
  double coast_s = 0.0;                 ///< bang_coast_bang
  std::optional<Shaper> shaper;         ///< shaped
  std::vector<double> shaped_modes_rad_s;
  std::vector<double> mode_frequencies_rad_s;  ///< the oscillatory modes at the final pitch
  SimulationResult simulation;
  std::vector<double> pointing_error_rad;  ///< th2 + th3 + th4 - angle at each output
  /// The first output time after which |pointing error| <= band until the
  /// horizon; unset if the last output is outside the band.
  std::optional<double> time_to_quiet_s;
  /// T + V at the slew's end (the rigid antenna is at rest there); unset
  /// if the simulation did not reach the slew's end.
  std::optional<double> residual_vibration_energy_J;
  /// The largest |torque| over the simulation (only meaningful, and only
  /// written, if the simulation completed).
  double peak_torque_Nm = 0.0;
  std::vector<SlewStiffnessCase> stiffness_cases;  ///< one per stiffness_scalings entry
  /// The first stiffness case that did not complete (null if all did).
  const SlewStiffnessCase* FirstIncompleteCase() const {
    for (const SlewStiffnessCase& c : stiffness_cases)
      if (!c.completed()) return &c;
    return nullptr;
  }
  double wall_time_s = 0.0;
};

/// The model with lambda1, lambda2, lambda4 scaled by `scaling` (the
/// gimbal's lambda3 and everything else unchanged).
AntennaModel ScaledStiffnessModel(const AntennaModel& model, double scaling);

/// The slew's torque profile for `options` on `model` (what RunSlew
/// simulates); fills result->profile, coast_s, shaper, the mode lists.
void BuildSlewProfile(const AntennaModel& model, const SlewOptions& options, SlewResult* result);

/// Simulates `result->profile` (then the damping) on `model`, fills the
/// simulation, pointing error, time to quiet, residual energy and peak
/// torque of `result`.
void SimulateSlew(const AntennaModel& model, const SlewOptions& options, SlewResult* result);

/// The profile, its simulation and the stiffness cases. Throws
/// std::invalid_argument for options that fail IsValid, a shaped mode the
/// model does not have, or a slew longer than the horizon.
SlewResult RunSlew(const AntennaModel& model, const SlewOptions& options);

}  // namespace antenna

#endif  // ANTENNA_SIM_SLEW_H_
