#ifndef ANTENNA_JOBS_MANEUVER_JOB_H_
#define ANTENNA_JOBS_MANEUVER_JOB_H_

// Job "maneuver": the nonlinear pitch maneuver (program IVP, section 3.5),
// its energy, and the rigid-body loads of G_FORCES (section 3.6).

#include <string>
#include <vector>

#include "model/antenna_model.h"
#include "sim/rigid_body_loads.h"
#include "sim/simulation.h"

namespace antenna {

/// How the torque profile is given; the job turns it into a TorqueProfile
/// with the model's rigid antenna inertia.
struct ProfileSpec {
  enum class Type { kBangBang, kBangCoastBang, kPiecewise } type = Type::kBangBang;
  double torque_Nm = 30.0;
  double angle_rad = 1.5707963267948966;  ///< bang-bang: the pitch to turn through
  double switch_off_s = 0.0;              ///< bang-coast-bang
  double switch_on_s = 0.0;               ///< bang-coast-bang
  TorqueProfile piecewise;                ///< piecewise: used as given
};

TorqueProfile MakeProfile(const ProfileSpec& spec, double rigid_inertia_kgm2);

struct ManeuverJobInput {
  ProfileSpec profile;
  double free_time_s = 70.0;  ///< simulated after the last switch
  int output_points = 301;
  State initial_state{};
  IntegratorOptions integrator;
};

struct ManeuverJobResult {
  ModelVariant variant = ModelVariant::kConsistent;
  TorqueProfile profile;
  double rigid_inertia_kgm2 = 0.0;
  double tau1_s = 0.0, tau2_s = 0.0;  ///< first interior and last switch times
  State at_tau1{}, at_tau2{};
  SimulationResult simulation;
  std::vector<RigidPitch> rigid_pitch;  ///< alpha(t), alpha'(t) of (3.1) on the grid
  std::vector<double> vibrational_energy_J;  ///< TE' = T + V - 1/2 I_A alpha'^2
  std::vector<GimbalLoads> loads;            ///< G_FORCES on the grid
  double energy_at_tau2_J = 0.0;
  /// max |E(t) - E(tau2)| / E(tau2) for t > tau2 (no torque, no damping).
  double relative_energy_drift_after_maneuver = 0.0;
  /// Energy balance: max |T + V - W_motor| / max(T + V) over the run, with
  /// the motor's work W = sum over segments of u b^T dq (exact for constant u).
  double energy_balance_error = 0.0;
  double wall_time_s = 0.0;
  double simulation_wall_time_s = 0.0;  ///< the integration alone
};

ManeuverJobResult RunManeuverJob(const AntennaModel& model, const ManeuverJobInput& input);

}  // namespace antenna

#endif  // ANTENNA_JOBS_MANEUVER_JOB_H_
