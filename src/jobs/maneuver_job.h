#ifndef ANTENNA_JOBS_MANEUVER_JOB_H_
#define ANTENNA_JOBS_MANEUVER_JOB_H_

// Job "maneuver": the nonlinear pitch maneuver (program IVP, section 3.5),
// its energy, and the rigid-body loads of G_FORCES (section 3.6).

#include <optional>
#include <string>
#include <vector>

#include "core/option_schema.h"
#include "model/antenna_model.h"
#include "sim/appendix_checks.h"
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
  /// Appendix B: the Shuttle's pitch inertia I_yy [kg m^2]
  /// (maneuver.appendix_b.shuttle_inertia_kgm2).
  double shuttle_inertia_kgm2 = 8.9134e6;
  /// Appendix B's own readings of diagram 3.1, th1^ [rad] and T [s]
  /// (maneuver.appendix_b.theta1_amplitude_rad, .period_s; both or neither):
  /// the rotation is then also computed from them.
  std::optional<double> given_theta1_amplitude_rad, given_period_s;

  /// Errors name the problem-file key (maneuver.*, integrator.*) first.
  bool IsValid(std::string* error) const;
};
/// The scalar keys of `maneuver:` (core/option_schema.h).
const OptionSchema<ManeuverJobInput>& ManeuverOptionSchema();

/// Largest deviations over the run (for the summary).
struct ManeuverPeaks {
  double theta1_rad = 0.0, theta2_rad = 0.0, theta3_minus_alpha_rad = 0.0, theta4_rad = 0.0;
  double vibrational_energy_J = 0.0;
  double static_base_moment_Nm = 0.0;  ///< max |M1| of G_FORCES
  double static_theta4_rad = 0.0;      ///< max |Theta4| of (3.61)
};

struct ManeuverJobResult {
  ModelVariant variant = ModelVariant::kConsistent;
  TorqueProfile profile;
  double rigid_inertia_kgm2 = 0.0;
  double tau1_s = 0.0, tau2_s = 0.0;  ///< first interior and last switch times
  /// The states at tau1 and tau2; unset if the integration stopped before.
  std::optional<State> at_tau1, at_tau2;
  SimulationResult simulation;
  std::vector<RigidPitch> rigid_pitch;  ///< alpha(t), alpha'(t) of (3.1) on the grid
  std::vector<double> vibrational_energy_J;  ///< TE' = T + V - 1/2 I_A alpha'^2
  std::vector<GimbalLoads> loads;            ///< G_FORCES on the grid
  std::optional<double> energy_at_tau2_J;
  /// max |E(t) - E(tau2)| / E(tau2) for t > tau2 (no torque, no damping);
  /// unset unless the run went past tau2.
  std::optional<double> relative_energy_drift_after_maneuver;
  ManeuverPeaks peaks;
  /// Energy balance: max |T + V - W_motor| / max(T + V) over the run, with
  /// the motor's work W = sum over segments of u b^T dq (exact for constant u).
  double energy_balance_error = 0.0;
  /// Appendix B: th1 after tau2 (amplitude, period), the Shuttle's rotation
  /// from them, and lambda1 max|th1| (after tau2 and over the whole run);
  /// unset unless the run has at least two upward crossings after tau2.
  struct ShuttleRotation {
    Oscillation theta1_after_tau2;
    double rotation_amplitude_rad = 0.0;
    double base_moment_after_tau2_Nm = 0.0;
    double base_moment_max_Nm = 0.0;
    std::optional<double> rotation_from_given_rad;  ///< from the given readings
  };
  std::optional<ShuttleRotation> shuttle;
  /// Appendix C: the accelerometer transform on this trajectory.
  MastSensorGeometry sensors;
  AccelerometerCheck accelerometers;
  double wall_time_s = 0.0;
  double simulation_wall_time_s = 0.0;  ///< the integration alone
};

ManeuverJobResult RunManeuverJob(const AntennaModel& model, const ManeuverJobInput& input);

}  // namespace antenna

#endif  // ANTENNA_JOBS_MANEUVER_JOB_H_
