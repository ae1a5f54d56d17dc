#include "jobs/maneuver_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <stdexcept>

#include "model/cantilever.h"

namespace antenna {

TorqueProfile MakeProfile(const ProfileSpec& spec, double inertia) {
  switch (spec.type) {
    case ProfileSpec::Type::kBangBang:
      return BangBangProfile(spec.torque_Nm, inertia, spec.angle_rad);
    case ProfileSpec::Type::kBangCoastBang:
      return BangCoastBangProfile(spec.torque_Nm, spec.switch_off_s, spec.switch_on_s);
    case ProfileSpec::Type::kPiecewise:
      return spec.piecewise;
  }
  return {};
}

const OptionSchema<ManeuverJobInput>& ManeuverOptionSchema() {
  using O = ManeuverJobInput;
  static const OptionSchema<O> schema = {
      NumberOption("free_time_s", &O::free_time_s, Closed(0.0, kMaxSimulatedTimeS), "s",
                   "simulated after the profile's last switch"),
      IntegerOption("output_points", &O::output_points, 2, kMaxOutputPoints, "samples of maneuver.csv"),
  };
  return schema;
}

bool ManeuverJobInput::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  const ProfileSpec& p = profile;
  double end_s = 0.0;
  switch (p.type) {
    case ProfileSpec::Type::kBangBang:
      if (!(p.torque_Nm > 0.0 && p.torque_Nm <= kMaxTorqueNm)) return fail("maneuver.profile.torque_Nm: must be in (0, 1e4] Nm");
      if (!(p.angle_rad > 0.0 && p.angle_rad <= 2.0 * std::numbers::pi)) {
        return fail("maneuver.profile.angle_deg: must be in (0, 360] deg");
      }
      break;
    case ProfileSpec::Type::kBangCoastBang:
      if (!(p.torque_Nm > 0.0 && p.torque_Nm <= kMaxTorqueNm)) return fail("maneuver.profile.torque_Nm: must be in (0, 1e4] Nm");
      if (!(p.switch_off_s > 0.0)) return fail("maneuver.profile.switch_off_s: must be positive");
      if (!(p.switch_on_s > p.switch_off_s)) {
        return fail("maneuver.profile.switch_on_s: switch times out of order: switch_on_s must follow switch_off_s");
      }
      end_s = p.switch_on_s + p.switch_off_s;
      break;
    case ProfileSpec::Type::kPiecewise: {
      const TorqueProfile& w = p.piecewise;
      if (w.torques_Nm.empty()) return fail("maneuver.profile.segments: needs at least one segment");
      if (w.switch_times_s.size() != w.torques_Nm.size() + 1) return fail("maneuver.profile.segments: one until_s per segment");
      for (std::size_t i = 0; i < w.torques_Nm.size(); ++i) {
        const std::string at = "maneuver.profile.segments[" + std::to_string(i) + "]";
        if (!(w.switch_times_s[i + 1] > w.switch_times_s[i])) {
          return fail(at + ".until_s: switch times out of order: each until_s must exceed the previous");
        }
        if (!(std::abs(w.torques_Nm[i]) <= kMaxTorqueNm)) return fail(at + ".torque_Nm: must be in [-1e4, 1e4] Nm");
      }
      end_s = w.switch_times_s.back();
      break;
    }
  }
  std::string inner;
  if (!CheckOptions(ManeuverOptionSchema(), *this, &inner)) return fail("maneuver." + inner);
  if (end_s > kMaxSimulatedTimeS) return fail("maneuver.profile: the profile may last at most 1e5 s");
  for (double v : initial_state) {
    if (!(std::abs(v) <= kMaxInitialStateMagnitude)) {
      return fail("maneuver.initial_state: each entry must be in [-10, 10] rad or rad/s");
    }
  }
  if (!(shuttle_inertia_kgm2 > 0.0 && shuttle_inertia_kgm2 <= 1e12))
    return fail("maneuver.appendix_b.shuttle_inertia_kgm2: must be in (0, 1e12] kg m^2");
  if (given_theta1_amplitude_rad.has_value() != given_period_s.has_value())
    return fail("maneuver.appendix_b.period_s: give theta1_amplitude_rad and period_s together");
  if (given_theta1_amplitude_rad && !(*given_theta1_amplitude_rad > 0.0 && *given_theta1_amplitude_rad <= 1.0))
    return fail("maneuver.appendix_b.theta1_amplitude_rad: must be in (0, 1] rad");
  if (given_period_s && !(*given_period_s > 0.0 && *given_period_s <= 1e5))
    return fail("maneuver.appendix_b.period_s: must be in (0, 1e5] s");
  if (!integrator.IsValid(&inner)) return fail("integrator." + inner);
  return true;
}

ManeuverJobResult RunManeuverJob(const AntennaModel& model, const ManeuverJobInput& input) {
  const auto start = std::chrono::steady_clock::now();
  ManeuverJobResult r;
  r.variant = model.variant();
  r.rigid_inertia_kgm2 = model.RigidAntennaInertia();
  r.profile = MakeProfile(input.profile, r.rigid_inertia_kgm2);
  std::string error;
  if (!input.IsValid(&error)) throw std::invalid_argument(error);
  if (!r.profile.IsValid(&error)) throw std::invalid_argument(error);
  if (r.profile.switch_times_s.size() < 2) throw std::invalid_argument("the maneuver needs a torque profile");
  const std::vector<double>& sw = r.profile.switch_times_s;
  r.tau1_s = sw.size() > 2 ? sw[1] : sw.back();
  r.tau2_s = sw.back();

  MotorLaw motor;
  motor.profile = r.profile;
  SimulationSetup setup;
  setup.t0_s = 0.0;
  setup.t_end_s = r.tau2_s + input.free_time_s;
  setup.output_points = input.output_points;
  setup.x0 = input.initial_state;
  setup.gimbal_rest_rad = 0.0;  // no gimbal spring during a maneuver
  setup.integrator = input.integrator;
  const auto sim_start = std::chrono::steady_clock::now();
  r.simulation = SimulateNonlinear(model, motor, setup);
  r.simulation_wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - sim_start).count();

  const IntegrationResult& traj = r.simulation.integration;
  const Eigen::Vector4d b = model.MotorInputVector();
  double work = 0.0, worst_balance = 0.0, max_energy = 0.0;
  const double e0 = r.simulation.energy_J.empty() ? 0.0 : r.simulation.energy_J.front();
  for (size_t i = 0; i < traj.t.size(); ++i) {
    const double t = traj.t[i];
    r.rigid_pitch.push_back(RigidPitchAt(r.profile, r.rigid_inertia_kgm2, t));
    const double rate = r.rigid_pitch.back().rate_rad_s;
    r.vibrational_energy_J.push_back(r.simulation.energy_J[i] -
                                     0.5 * r.rigid_inertia_kgm2 * rate * rate);
    r.loads.push_back(RigidBodyGimbalLoads(model, r.profile, t));
    if (t == r.tau1_s) r.at_tau1 = traj.x[i];
    if (t == r.tau2_s) {
      r.at_tau2 = traj.x[i];
      r.energy_at_tau2_J = r.simulation.energy_J[i];
    }
    ManeuverPeaks& pk = r.peaks;
    pk.theta1_rad = std::max(pk.theta1_rad, std::abs(traj.x[i][0]));
    pk.theta2_rad = std::max(pk.theta2_rad, std::abs(traj.x[i][1]));
    pk.theta3_minus_alpha_rad =
        std::max(pk.theta3_minus_alpha_rad, std::abs(traj.x[i][2] - r.rigid_pitch.back().angle_rad));
    pk.theta4_rad = std::max(pk.theta4_rad, std::abs(traj.x[i][3]));
    pk.vibrational_energy_J = std::max(pk.vibrational_energy_J, r.vibrational_energy_J.back());
    pk.static_base_moment_Nm = std::max(pk.static_base_moment_Nm, std::abs(r.loads.back().base_moment_Nm));
    pk.static_theta4_rad = std::max(pk.static_theta4_rad, std::abs(r.loads.back().theta4_static_rad));
    if (i > 0) {
      // The torque is constant between two output times (switch times are
      // output times): W += u(t_{i-1}) b^T (q_i - q_{i-1}).
      double dq = 0.0;
      for (int k = 0; k < 4; ++k) dq += b(k) * (traj.x[i][k] - traj.x[i - 1][k]);
      work += r.profile.TorqueAt(traj.t[i - 1]) * dq;
    }
    max_energy = std::max(max_energy, std::abs(r.simulation.energy_J[i]));
    worst_balance = std::max(worst_balance, std::abs(r.simulation.energy_J[i] - e0 - work));
  }
  r.energy_balance_error = max_energy > 0 ? worst_balance / max_energy : 0.0;
  if (r.energy_at_tau2_J && *r.energy_at_tau2_J > 0.0 && !traj.t.empty() && traj.t.back() > r.tau2_s) {
    double drift = 0.0;
    for (size_t i = 0; i < traj.t.size(); ++i) {
      if (traj.t[i] <= r.tau2_s) continue;
      drift = std::max(drift, std::abs(r.simulation.energy_J[i] - *r.energy_at_tau2_J) / *r.energy_at_tau2_J);
    }
    r.relative_energy_drift_after_maneuver = drift;
  }
  // Appendix B.
  const double lambda1 = model.parameters().mast.base_stiffness_Nm_per_rad;
  std::vector<double> theta1(traj.t.size());
  for (size_t i = 0; i < traj.t.size(); ++i) theta1[i] = traj.x[i][0];
  const Oscillation after = OscillationAfter(traj.t, theta1, r.tau2_s);
  if (after.upward_crossings >= 2) {
    ManeuverJobResult::ShuttleRotation sr;
    sr.theta1_after_tau2 = after;
    sr.rotation_amplitude_rad =
        ShuttleRotationAmplitude(lambda1, after.amplitude, after.period_s, input.shuttle_inertia_kgm2);
    sr.base_moment_after_tau2_Nm = lambda1 * after.amplitude;
    sr.base_moment_max_Nm = lambda1 * r.peaks.theta1_rad;
    if (input.given_theta1_amplitude_rad)
      sr.rotation_from_given_rad = ShuttleRotationAmplitude(lambda1, *input.given_theta1_amplitude_rad,
                                                            *input.given_period_s, input.shuttle_inertia_kgm2);
    r.shuttle = sr;
  }
  // Appendix C: the sensors at the top and at the crossover point of the
  // idealised mast's second mode (section 2.2).
  r.sensors.link1_length_m = model.link1_length_m();
  r.sensors.link2_length_m = model.link2_length_m();
  r.sensors.crossover_m =
      IdealizedMastCrossover(MastDataParameters{}) * (model.link1_length_m() + model.link2_length_m());
  r.accelerometers = CheckAccelerometers(model, r.simulation, r.sensors, setup.gimbal_rest_rad);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace antenna
