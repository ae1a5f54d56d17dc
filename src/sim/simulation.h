#ifndef ANTENNA_SIM_SIMULATION_H_
#define ANTENNA_SIM_SIMULATION_H_

// Time responses of the model: the nonlinear equations of motion (IVP, and
// IVPC's closed loop on the nonlinear plant) and the linearized system at a
// constant pitch angle (IVPC).

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "linear/linearization.h"
#include "model/antenna_model.h"
#include "sim/integrator.h"
#include "sim/torque_profile.h"

namespace antenna {

/// Bounds of the time histories (the maneuver, response, slew and
/// verification runs).
inline constexpr int kMaxOutputPoints = 100000;   ///< output_points
inline constexpr double kMaxSimulatedTimeS = 1e5;  ///< simulated time [s]
inline constexpr double kMaxTorqueNm = 1e4;        ///< any motor torque [Nm]
/// The shortest horizon a time history may have [s]: ten steps of the
/// integrators' default first step (1 ms). A horizon of 1e-300 s was in
/// range but an internal error ("Integrate: need at least two output
/// times": its output times do not differ in double precision).
inline constexpr double kMinSimulatedTimeS = 0.01;
/// The smallest motor limit [Nm]: a millinewton-metre, 3e4 times below the
/// report's 30 Nm motor. 5e-324 and 1e-300 Nm were in range but internal
/// errors: 1 / u_max overflows, a bang-bang slew lasts 1e152 s or longer.
inline constexpr double kMinTorqueNm = 1e-3;
inline constexpr double kMaxInitialStateMagnitude = 10.0;  ///< |x_i| [rad, rad/s]

using Vector8d = Eigen::Matrix<double, 8, 1>;

/// A feedback controller with states, from the deviations z = x - x_ref
/// (the 8 design states) to the motor torque: x_k' = a x_k + b z,
/// u_fb = c x_k + d z (the realised controller of design/controller.h with
/// its measurement selection folded into b and d). Its states start at 0
/// when the feedback starts and stay 0 before (the convention of the
/// design's loop, MemberLoop in design/formulation_options.h).
struct ControllerDynamics {
  Eigen::MatrixXd a;  ///< n_k x n_k
  Eigen::MatrixXd b;  ///< n_k x 8
  Eigen::MatrixXd c;  ///< 1 x n_k
  Eigen::MatrixXd d;  ///< 1 x 8
  int states() const { return static_cast<int>(a.rows()); }
  /// Sizes consistent, at least one state, every entry finite.
  bool IsValid(std::string* error) const;
};

/// The gimbal motor: an open-loop profile, plus optionally full-state
/// feedback u = -k . (x - x_ref) with x_ref = (0, 0, reference_pitch, 0, 0...)
/// (5.30), or a controller with states (`controller`, then `gain_si` is
/// not used), clipped to |u| <= saturation_Nm.
struct MotorLaw {
  TorqueProfile profile;
  bool feedback = false;
  Vector8d gain_si = Vector8d::Zero();  ///< k [Nm/rad, Nm s/rad]
  double reference_pitch_rad = 0.0;
  double saturation_Nm = std::numeric_limits<double>::infinity();
  /// The feedback acts from this time on (default: always); the profile's
  /// last switch time, for a slew followed by damping. It should be a
  /// switch time of the profile (an integration breakpoint); with a
  /// controller with states it must be one (or before the start, or
  /// +infinity: never), else std::invalid_argument.
  double feedback_start_s = -std::numeric_limits<double>::infinity();

  /// With feedback: a controller with states instead of gain_si.
  std::optional<ControllerDynamics> controller;

  /// The torque at time t for the state x (absolute coordinates);
  /// `*clipped` is set if the saturation limited it. With a controller,
  /// `controller_state` is its x_k (null: 0).
  double Torque(double t, const State& x, bool* clipped = nullptr,
                const double* controller_state = nullptr) const;
};

/// The report's normalised gains (5.37) to SI: k = m L^3 g, so that
/// u = -m L^3 g . z (errata note "Gains").
Vector8d GainsToSi(const Vector8d& report_units, double normalization_kgm2);

struct SimulationSetup {
  double t0_s = 0.0;
  double t_end_s = 0.0;
  int output_points = 301;
  State x0{};                    ///< initial state
  double gimbal_rest_rad = 0.0;  ///< rest angle of the gimbal spring lambda3
  IntegratorOptions integrator;

  bool IsValid(std::string* error) const;
};

struct SimulationResult {
  IntegrationResult integration;  ///< the plant's 8 states
  /// The controller's states at each output time (MotorLaw::controller;
  /// empty without one).
  std::vector<Eigen::VectorXd> controller_states;
  std::vector<double> torque_Nm;  ///< motor torque at each output time
  std::vector<double> energy_J;   ///< T + V at each output time
  bool saturated = false;         ///< the clipping was active at an output time
};

/// Integrates the nonlinear equations of motion (dynamics/lagrange.h).
SimulationResult SimulateNonlinear(const AntennaModel& model, const MotorLaw& motor,
                                   const SimulationSetup& setup);

/// Integrates the linearized system M dq'' + C dq' + K dq = b u about the
/// pitch `system.pitch_angle_rad`; states are deviations (th3 - alpha).
/// The motor's reference pitch is ignored: the reference is dq = 0.
SimulationResult SimulateLinear(const LinearizedSystem& system, const MotorLaw& motor,
                                const SimulationSetup& setup);

}  // namespace antenna

#endif  // ANTENNA_SIM_SIMULATION_H_
