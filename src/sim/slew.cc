#include "sim/slew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "linear/eigen_analysis.h"
#include "linear/linearization.h"

namespace antenna {

const OptionSchema<SlewOptions>& SlewOptionSchema() {
  using O = SlewOptions;
  static const OptionSchema<O> schema = {
      NumberOption("torque_Nm", &O::torque_Nm, OpenClosed(0.0, kMaxTorqueNm), "Nm", "the motor's limit"),
      NumberOption("horizon_s", &O::horizon_s, OpenClosed(0.0, kMaxSlewHorizonS), "s",
                   "simulated from the start of the slew (longer than the slew)"),
      IntegerOption("output_points", &O::output_points, 2, kMaxOutputPoints, "the time to quiet's resolution"),
  };
  return schema;
}

bool SlewOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(angle_rad > 0.0 && angle_rad <= 2.0 * std::numbers::pi)) return fail("slew.angle_deg: must be in (0, 360] deg");
  std::string inner;
  if (!CheckOptions(SlewOptionSchema(), *this, &inner)) return fail("slew." + inner);
  if (coast_s && !(*coast_s >= 0.0 && *coast_s <= 1e4)) return fail("slew.profile.coast_s: must be in [0, 1e4] s");
  if (shaped_modes.size() > static_cast<size_t>(kMaxShapedModes))
    return fail("slew.profile.modes: at most " + std::to_string(kMaxShapedModes) + " modes");
  for (size_t i = 0; i < shaped_modes.size(); ++i) {
    if (shaped_modes[i] < 1 || shaped_modes[i] > kMaxShapedModes)
      return fail("slew.profile.modes: each must be between 1 and " + std::to_string(kMaxShapedModes));
    for (size_t j = 0; j < i; ++j)
      if (shaped_modes[j] == shaped_modes[i]) return fail("slew.profile.modes: mode " + std::to_string(shaped_modes[i]) + " twice");
  }
  if (!(ei_tolerance >= 0.0 && ei_tolerance < 1.0)) return fail("slew.profile.ei_tolerance: must be in [0, 1)");
  if (!mode_shapers.empty() && mode_shapers.size() != shaped_modes.size())
    return fail("slew.profile.shaper: a list of shapers needs one per entry of modes");
  if (switch_fractions.size() > static_cast<size_t>(kMaxSwitchFractions))
    return fail("slew.profile.fractions: at most " + std::to_string(kMaxSwitchFractions) + " switch fractions");
  for (size_t i = 0; i < switch_fractions.size(); ++i) {
    const double lo = i == 0 ? 0.0 : switch_fractions[i - 1];
    if (!(switch_fractions[i] > lo && switch_fractions[i] < 0.5))
      return fail("slew.profile.fractions: must be strictly increasing inside (0, 0.5)");
  }
  if (profile == SlewProfileKind::kSymmetricSwitches && !(SymmetricSwitchAngleFactor(switch_fractions) > 0.0))
    return fail("slew.profile.fractions: these switches turn the antenna backwards");
  if (!(std::abs(angle_trim_rad) <= kMaxAngleTrimRad)) return fail("slew.profile.angle_trim_urad: must be within +-10000 urad");
  if (!(std::abs(middle_shift_s) <= kMaxMiddleShiftS)) return fail("slew.profile.middle_shift_s: must be within +-10 s");
  if (stiffness_scalings.size() > static_cast<size_t>(kMaxStiffnessScalings))
    return fail("slew.stiffness_scalings: at most " + std::to_string(kMaxStiffnessScalings) + " scalings");
  for (double f : stiffness_scalings)
    if (!(f >= 0.1 && f <= 10.0)) return fail("slew.stiffness_scalings: each must be in [0.1, 10]");
  if (!(band_rad > 0.0 && band_rad <= 1.0)) return fail("slew.band_urad: must be in (0, 1e6] urad");
  if (!integrator.IsValid(&inner)) return fail("integrator." + inner);
  return true;
}

AntennaModel ScaledStiffnessModel(const AntennaModel& model, double scaling) {
  SystemParameters p = model.parameters();
  p.mast.base_stiffness_Nm_per_rad *= scaling;
  p.mast.joint_stiffness_Nm_per_rad *= scaling;
  p.antenna.dish_stiffness_Nm_per_rad *= scaling;
  return AntennaModel(p, model.variant());
}

void BuildSlewProfile(const AntennaModel& model, const SlewOptions& in, SlewResult* result) {
  SlewResult& r = *result;
  const double inertia = model.RigidAntennaInertia();
  // The oscillatory modes of the linearized model at the final pitch.
  const LinearizedSystem linear = Linearize(model, in.angle_rad);
  const ModalAnalysis analysis = AnalyzeModes(linear.FirstOrderA(), linear.FirstOrderB(), EigenAnalysisOptions{});
  r.mode_frequencies_rad_s.clear();
  for (const Mode& m : analysis.modes)
    if (m.kind == ModeKind::kOscillatory) r.mode_frequencies_rad_s.push_back(m.natural_frequency_rad_s);

  switch (in.profile) {
    case SlewProfileKind::kBangBang:
      r.profile = BangBangProfile(in.torque_Nm, inertia, in.angle_rad);
      break;
    case SlewProfileKind::kCoast: {
      if (in.coast_s) {
        r.coast_s = *in.coast_s;
      } else {
        if (r.mode_frequencies_rad_s.empty())
          throw std::invalid_argument("slew.profile.type: the model has no flexible mode to time the coast by");
        r.coast_s = std::numbers::pi / r.mode_frequencies_rad_s.front();  // half a period (3.7)
      }
      r.profile = CoastProfile(in.torque_Nm, inertia, in.angle_rad, r.coast_s);
      break;
    }
    case SlewProfileKind::kShaped:
    case SlewProfileKind::kSymmetricSwitches: {
      const TorqueProfile unshaped =
          in.profile == SlewProfileKind::kShaped
              ? BangBangProfile(in.torque_Nm, inertia, in.angle_rad)
              : SymmetricSwitchProfile(in.torque_Nm, inertia, in.angle_rad + in.angle_trim_rad, in.switch_fractions,
                                       in.middle_shift_s);
      // shaped: all modes unless listed; symmetric_switches: only the
      // listed ones (the switches themselves handle the others).
      std::vector<int> chosen = in.shaped_modes;
      if (chosen.empty() && in.profile == SlewProfileKind::kShaped)
        for (size_t k = 0; k < r.mode_frequencies_rad_s.size(); ++k) chosen.push_back(static_cast<int>(k) + 1);
      if (chosen.empty()) {
        r.profile = unshaped;
        break;
      }
      // The shaper on the chosen modes of the linearized model at `pitch`.
      auto shaper_at = [&](const std::vector<double>& frequencies, std::vector<double>* used) {
        Shaper shaper{{0.0}, {1.0}};
        for (size_t j = 0; j < chosen.size(); ++j) {
          const int k = chosen[j];
          const ShaperKind kind = in.mode_shapers.empty() ? in.shaper : in.mode_shapers[j];
          if (k > static_cast<int>(frequencies.size()))
            throw std::invalid_argument("slew.profile.modes: the model has " + std::to_string(frequencies.size()) +
                                        " flexible modes, not " + std::to_string(k));
          const double omega = frequencies[k - 1];
          if (used) used->push_back(omega);
          shaper = Convolve(shaper, MakeShaper(kind, omega, in.ei_tolerance));
        }
        return shaper;
      };
      const Shaper shaper = shaper_at(r.mode_frequencies_rad_s, &r.shaped_modes_rad_s);
      r.shaper = shaper;
      r.profile = ShapeProfile(unshaped, shaper);
      break;
    }
  }
  r.slew_end_s = r.profile.end_time_s();
}

void SimulateSlew(const AntennaModel& model, const SlewOptions& in, SlewResult* result) {
  SlewResult& r = *result;
  MotorLaw motor;
  motor.profile = r.profile;
  motor.saturation_Nm = in.torque_Nm;
  if (in.gains_si) {
    motor.feedback = true;
    motor.gain_si = *in.gains_si;
    motor.reference_pitch_rad = in.angle_rad;
    motor.feedback_start_s = r.slew_end_s;
  }
  SimulationSetup setup;
  setup.t_end_s = in.horizon_s;
  setup.output_points = in.output_points;
  setup.gimbal_rest_rad = 0.0;
  setup.integrator = in.integrator;
  r.simulation = SimulateNonlinear(model, motor, setup);

  const IntegrationResult& traj = r.simulation.integration;
  r.pointing_error_rad.clear();
  r.peak_torque_Nm = 0.0;
  r.residual_vibration_energy_J.reset();
  for (size_t i = 0; i < traj.t.size(); ++i) {
    const State& x = traj.x[i];
    r.pointing_error_rad.push_back(x[1] + x[2] + x[3] - in.angle_rad);
    r.peak_torque_Nm = std::max(r.peak_torque_Nm, std::abs(r.simulation.torque_Nm[i]));
    if (traj.t[i] == r.slew_end_s) r.residual_vibration_energy_J = r.simulation.energy_J[i];
  }
  r.time_to_quiet_s.reset();
  if (traj.completed()) r.time_to_quiet_s = TimeToQuiet(traj.t, r.pointing_error_rad, in.band_rad);
}

SlewResult RunSlew(const AntennaModel& model, const SlewOptions& in) {
  const auto start = std::chrono::steady_clock::now();
  std::string error;
  if (!in.IsValid(&error)) throw std::invalid_argument(error);
  SlewResult r;
  r.variant = model.variant();
  BuildSlewProfile(model, in, &r);
  if (r.slew_end_s >= in.horizon_s)
    throw std::invalid_argument("slew.horizon_s: the slew itself lasts " + std::to_string(r.slew_end_s) +
                                " s, longer than the horizon");
  SimulateSlew(model, in, &r);
  for (double f : in.stiffness_scalings) {
    SlewResult scaled = r;  // the same profile
    SimulateSlew(ScaledStiffnessModel(model, f), in, &scaled);
    SlewStiffnessCase c;
    c.scaling = f;
    c.termination = scaled.simulation.integration.termination;
    c.message = scaled.simulation.integration.message;
    if (c.completed()) {
      c.time_to_quiet_s = scaled.time_to_quiet_s;
      c.residual_vibration_energy_J = scaled.residual_vibration_energy_J;
      c.peak_torque_Nm = scaled.peak_torque_Nm;
    }
    r.stiffness_cases.push_back(c);
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace antenna
