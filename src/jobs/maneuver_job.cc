#include "jobs/maneuver_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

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

ManeuverJobResult RunManeuverJob(const AntennaModel& model, const ManeuverJobInput& input) {
  const auto start = std::chrono::steady_clock::now();
  ManeuverJobResult r;
  r.variant = model.variant();
  r.rigid_inertia_kgm2 = model.RigidAntennaInertia();
  r.profile = MakeProfile(input.profile, r.rigid_inertia_kgm2);
  std::string error;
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
  if (r.energy_at_tau2_J > 0.0) {
    for (size_t i = 0; i < traj.t.size(); ++i) {
      if (traj.t[i] <= r.tau2_s) continue;
      r.relative_energy_drift_after_maneuver =
          std::max(r.relative_energy_drift_after_maneuver,
                   std::abs(r.simulation.energy_J[i] - r.energy_at_tau2_J) / r.energy_at_tau2_J);
    }
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace antenna
