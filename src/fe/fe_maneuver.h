#ifndef ANTENNA_FE_FE_MANEUVER_H_
#define ANTENNA_FE_FE_MANEUVER_H_

// The pitch maneuver on the finite-element mast, and the clipped closed
// loop after it: the FE model's own post-maneuver state, so that a design
// is checked on the FE model from where the FE model is when the slew ends.
//
// During the slew the gimbal angle is large, so the system's modes at one
// pitch do not apply. The coordinates are p = (xi, th3, th4): xi the lowest
// r modes of the clamped beam with the offset structure M0 (mass on the top
// deflection, M0 L0^2 on its slope, as the 4-DOF model's M0 on L0), th3 the
// gimbal angle, th4 the dish bending. The top's deflection and slope are
// J p (J: 4 x (r + 2)), and the boom and dish are the 4-DOF model's bodies
// (AntennaMassMatrix at the top coordinates):
//   T = 1/2 xi'^T xi' + 1/2 (J p')^T M_A(J p) (J p'),
//   V = 1/2 xi^T Omega^2 xi + 1/2 lambda3 th3^2 + 1/2 lambda4 th4^2,
// Lagrange's equations with M_A's derivatives by Jets (as dynamics/lagrange.h
// does for the 4-DOF model), the motor's torque on th3, the damper D on th3',
// and the mast's structural damping 2 zeta omega_i xi_i' on its modes.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/run_control.h"
#include "design/closed_loop.h"
#include "fe/fe_analysis.h"
#include "fe/fe_system.h"
#include "sim/integrator.h"
#include "sim/torque_profile.h"

namespace antenna {

/// Bound on the beam modes of the maneuver model.
inline constexpr int kMaxManeuverBeamModes = 200;

/// The integrator of the FE slew: the 4-DOF maneuver's (sim/integrator.h),
/// DOP853 at rtol 1e-10, atol 1e-12 (the state's angles are O(1) rad, the
/// beam's modal coordinates O(1e-3)); the time limit through its control.
inline IntegratorOptions FeManeuverIntegrator() {
  IntegratorOptions o;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-12;
  return o;
}

struct FeManeuverOptions {
  int beam_modes = 20;               ///< r, 1..kMaxManeuverBeamModes
  /// zeta of the mast's modal damping 2 zeta omega_i on each beam mode xi_i
  /// (the fe_modes job's structural_damping_ratio), [0, 1).
  double structural_damping_ratio = 0.0;
  IntegratorOptions integrator = FeManeuverIntegrator();
  bool IsValid(std::string* error) const;
};

struct FeManeuverResult {
  /// How the integration ended (time_limit, max_steps, diverged: the state
  /// at the last output reached, or none).
  IntegrationTermination termination = IntegrationTermination::kFailed;
  std::string message;
  IntegrationStats stats;
  bool completed() const { return termination == IntegrationTermination::kCompleted; }
  double end_time_s = 0.0;           ///< the profile's last switch (tau2)
  Eigen::VectorXd q, qd;             ///< at the end, in FeSystem coordinates at the final pitch
  double final_pitch_rad = 0.0;      ///< the pitch the deviations are taken from
  double top_slope_rad = 0.0;        ///< w'(L) at the end
  double gimbal_angle_rad = 0.0;     ///< th3 at the end
  /// Energy balance: |T + V - W_motor| / max(T + V) over the segments' ends.
  double energy_balance_error = 0.0;
  /// The motor's work over the slew and T + V at its end [J]: equal without
  /// damping; their difference is what the dampers took.
  double motor_work_J = 0.0, final_energy_J = 0.0;
};

/// Simulates `profile` from rest on the FE mast (the beam of `mesh`, the
/// bodies of `parameters`; the gimbal spring, if any, at rest at 0) and
/// returns the state at the profile's end as deviations from the linearized
/// system at `final_pitch_rad`. Throws std::invalid_argument for invalid
/// options, mesh or profile.
FeManeuverResult SimulateFeManeuver(const SystemParameters& parameters, const BeamMesh& mesh,
                                    const TorqueProfile& profile, double final_pitch_rad,
                                    const FeManeuverOptions& options = {});

/// The clipped closed loop on the modal model: eta'' + D_r eta' + Omega^2 eta
/// = beta u, u = clip(-k . (S_r eta, S_r eta'), +-saturation), from eta0,
/// eta0' over `horizon_s`, sampled at `samples` times, on the shared
/// integrator (its terminations: a diverging loop ends `diverged` with the
/// samples up to there; the time limit through the options' control).
struct FeClippedResponse {
  IntegrationTermination termination = IntegrationTermination::kFailed;
  std::string message;  ///< why it stopped, if not completed
  IntegrationStats stats;
  bool completed() const { return termination == IntegrationTermination::kCompleted; }
  std::vector<double> t, torque_Nm, dish_angle_rad;
  double peak_torque_Nm = 0.0;
  bool saturated = false;
  /// 1 % settling time of the dish pointing angle w'(L) + th3 + th4
  /// (SettlingTime); negative if it does not settle in the horizon.
  double settling_time_s = -1.0;
};
/// `dish` (r): the dish pointing angle's row on eta. Throws
/// std::invalid_argument for sizes that do not match or invalid options.
FeClippedResponse SimulateFeClippedResponse(const FeModalModel& model, const Eigen::VectorXd& dish,
                                            const Vector8d& gains_si, const Eigen::VectorXd& eta0,
                                            const Eigen::VectorXd& eta0_rate, double saturation_Nm, double horizon_s,
                                            int samples, const IntegratorOptions& integrator = FeManeuverIntegrator());

}  // namespace antenna

#endif  // ANTENNA_FE_FE_MANEUVER_H_
