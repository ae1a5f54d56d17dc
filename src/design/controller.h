#ifndef ANTENNA_DESIGN_CONTROLLER_H_
#define ANTENNA_DESIGN_CONTROLLER_H_

// A controller as a linear system K(s; p) from named measurements to the
// motor torque (MATLAB's ss convention):
//
//   x_k' = A_k x_k + B_k y,   u = C_k x_k + D_k y     (SI units)
//
// and a controller structure: the map from its parameter vector p to
// K(s; p), with the derivatives d(A_k, B_k, C_k, D_k)/dp_i. Today's state
// feedback (section 5.3, (5.37)) is one structure: all 8 states measured,
// no controller states, D_k = -m L^3 g^T with p = g in the report's units;
// measured states (a subset of the 8) another (GainStructure).
// Every design summary writes its controller this way
// (kinds/kind_support.h: ControllerJson).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "design/closed_loop.h"
#include "design/output_feedback.h"
#include "linear/state_space.h"
#include "sim/simulation.h"

namespace antenna {

/// The names of the 4-DOF model's 8 states z = (dq, dq'), dq = (th1, th2,
/// th3 - alpha, th4): th1_rad ... th4_rate_rad_s.
const std::vector<std::string>& DesignStateNames();
/// The controller's output: the motor torque.
inline constexpr const char* kMotorTorqueName = "motor_torque_Nm";

class ControllerStructure {
 public:
  virtual ~ControllerStructure() = default;
  virtual const char* name() const = 0;
  virtual int num_parameters() const = 0;
  virtual std::vector<std::string> parameter_names() const = 0;
  /// K(s; p); throws std::invalid_argument for p of the wrong size.
  virtual StateSpaceSystem Realize(const Eigen::VectorXd& p) const = 0;
  /// d K / d p_i: the derivatives of A_k, B_k, C_k, D_k (names as Realize).
  virtual StateSpaceSystem Derivative(const Eigen::VectorXd& p, int i) const = 0;
};

/// A controller linear in its parameters with fixed dynamics (the form that
/// design/output_feedback.h closes around a plant):
///   x_k' = A_k x_k + B_k y,   u = -s p^T (P_y y + P_k x_k),
/// y the signals named `inputs` (plant outputs), x_k named `states`.
struct LinearParametrization {
  Eigen::MatrixXd a_k;  ///< n_k x n_k
  Eigen::MatrixXd b_k;  ///< n_k x n_y
  Eigen::MatrixXd p_y;  ///< n_p x n_y
  Eigen::MatrixXd p_k;  ///< n_p x n_k
  double scale = 1.0;   ///< s (m L^3: p in the report's units)
  std::vector<std::string> inputs, states;
  int num_parameters() const { return static_cast<int>(p_y.rows()); }
  /// Sizes consistent, names one each and distinct, entries finite, s > 0.
  bool IsValid(std::string* error) const;
  /// K(s; p) as a system: A_k, B_k, C_k = -s p^T P_k, D_k = -s p^T P_y.
  StateSpaceSystem Realize(const Eigen::VectorXd& p) const;
};

/// A controller of measured signals y = C_y z of the 8 design states:
/// u = -m L^3 p^T y, p in the report's units, so that the state gains
/// (5.37) are g = C_y^T p. The state feedback is C_y = I; a set of measured
/// states is rows of I (the structures of design/controller_registry.h).
/// With a roll-off (filter_rad_s > 0) each measured signal passes a
/// first-order low-pass of that corner first (FilteredMeasurementParametrization):
/// a controller with n_y states, whose low-frequency gains are still
/// g = C_y^T p. The design engine optimises p (design/formulation.h) on
/// Loop(plant), the output-feedback loop of the plant and the structure.
class GainStructure final : public ControllerStructure {
 public:
  /// `measurement` C_y (n_y x 8, 1 <= n_y <= 8) with one distinct name per
  /// row, of full row rank, every entry finite; `filter_rad_s` 0 (no
  /// filter) or in (0, 1e4] (then C_y must be rows of I: the filter's
  /// inputs are signals by name); throws std::invalid_argument naming what
  /// is wrong.
  GainStructure(std::string name, Eigen::MatrixXd measurement, std::vector<std::string> measurement_names,
                std::vector<std::string> parameter_names, double normalization_kgm2, double filter_rad_s = 0.0);
  const char* name() const override { return name_.c_str(); }
  int num_parameters() const override { return static_cast<int>(measurement_.rows()); }
  std::vector<std::string> parameter_names() const override { return parameter_names_; }
  StateSpaceSystem Realize(const Eigen::VectorXd& p) const override;
  StateSpaceSystem Derivative(const Eigen::VectorXd& p, int i) const override;

  /// The roll-off corner [rad/s], 0 for none.
  double filter_rad_s() const { return filter_rad_s_; }
  /// The closed loop of `plant` with this structure (design/output_feedback.h):
  /// without a filter the state feedback's loop with M = C_y, with one the
  /// plant and the n_y filter states (ClosedLoopOf).
  OutputFeedbackLoop Loop(const DesignPlant& plant) const;
  /// The closed loop of a plant of any size whose outputs include the
  /// measurements by name (ClosedLoopOf).
  OutputFeedbackLoop Loop(const StateSpaceSystem& plant) const;
  /// The structure as a controller linear in p: no states and P_y = I, or
  /// the roll-off (FilteredMeasurementParametrization). Needs measurements
  /// that are design states by name (rows of I).
  LinearParametrization Parametrization() const;
  /// C_y^T (8 x n_y): g = C_y^T p.
  const Eigen::MatrixXd& gain_map() const { return gain_map_; }
  /// g = C_y^T p [report units]; throws for p of the wrong size.
  Vector8d Gains(const Eigen::VectorXd& p) const;
  /// The p nearest to g in the least-squares sense (C_y^T p = g; for
  /// measured states the gains on them). Parameters(Gains(p)) = p.
  Eigen::VectorXd Parameters(const Vector8d& g) const;
  /// Gains(Parameters(g)): g with what the structure cannot realise removed
  /// (for measured states, the gains on the unmeasured ones set to 0).
  Vector8d Project(const Vector8d& g) const { return Gains(Parameters(g)); }

 private:
  std::string name_;
  Eigen::MatrixXd measurement_, gain_map_;
  std::vector<std::string> measurement_names_, parameter_names_;
  double normalization_kgm2_;
  double filter_rad_s_;
};

/// The state feedback u = -m L^3 g^T z, all 8 states measured (5.37),
/// p = g = (g1 ... g8) [report units]; with a roll-off of every state if
/// filter_rad_s > 0.
GainStructure StateFeedbackStructure(double normalization_kgm2, double filter_rad_s = 0.0);

/// The state feedback of SI gains k (u = -k^T z) as a system.
StateSpaceSystem StateFeedbackController(const Vector8d& gains_si);

/// The 4-DOF plant as a system: z' = F z + d u with F = A^-1 B0 and
/// d = A^-1 [0; b] (the first-order form of (5.5)), the motor torque
/// kMotorTorqueName [Nm] its one input, the 8 states its outputs (C = I,
/// D = 0, named DesignStateNames()). Feedback(DesignPlantSystem(plant),
/// controller) is ClosedLoopStateMatrix's loop; LoopAtInput gives L(s).
StateSpaceSystem DesignPlantSystem(const DesignPlant& plant);

/// Each measured state through its own first-order low-pass of corner
/// omega_f [rad/s] (a sensor's bandwidth; the "filtering out the higher
/// modes" of appendix C), then a gain each:
///   x_k,i' = omega_f (y_i - x_k,i),   u = -s p^T x_k,
/// so that at low frequency it is the static feedback u = -s p^T y of the
/// same states. States "<name>_filtered". Throws std::invalid_argument for
/// an unknown or repeated state or omega_f outside (0, 1e4].
LinearParametrization FilteredMeasurementParametrization(const std::vector<std::string>& measured_states,
                                                         double corner_rad_s, double normalization_kgm2);

/// The closed loop of the 4-DOF plant (its first-order form
/// A z' = B0 z + [0; b] u, outputs the 8 design states) with a controller
/// linear in its parameters, as an output-feedback loop on x = (z, x_k):
/// E = diag(A, I), A0 = [[B0, 0], [B_k S, A_k]], b = [[0; b]; 0],
/// M = [P_y S, P_k], s the controller's. Throws std::invalid_argument for
/// a controller of signals that are not design states.
OutputFeedbackLoop ClosedLoopOf(const DesignPlant& plant, const LinearParametrization& controller);

/// The closed loop of a plant of any size (x' = A x + B u, y = C x + D u;
/// the FE mast on r modes: fe/fe_analysis.h FeModalSystem) with a
/// controller linear in its parameters: E = I, A0 = [[A, 0], [B_k S C,
/// A_k]], b = [B_e; 0], M = [P_y S C, P_k] (S picks the measured outputs
/// by name, e the motor torque input). Throws std::invalid_argument for
/// signals that do not connect, or a measured output with a direct term in
/// the torque (D S e != 0: not an output-feedback loop of this form).
OutputFeedbackLoop ClosedLoopOf(const StateSpaceSystem& plant, const LinearParametrization& controller);

/// The closed loop of the plant's first-order form A z' = B0 z + [0; b] u
/// with a controller of some of the 8 states (its inputs named from
/// DesignStateNames(), each once, in any order: y = S z; one output, the
/// torque): the state matrix of (z, x_k),
///   [[A^-1 (B0 + [0; b] D_k S), A^-1 [0; b] C_k], [B_k S, A_k]].
/// Throws std::invalid_argument for a controller of other signals.
Eigen::MatrixXd ClosedLoopStateMatrix(const DesignPlant& plant, const StateSpaceSystem& controller);

/// A controller with states of some of the 8 design states (inputs named
/// from DesignStateNames(), one output, the torque [Nm]) as the motor's
/// law of the simulations (sim/simulation.h): b and d on all 8 deviations,
/// b S and d S. Throws std::invalid_argument for a controller without
/// states (the motor's gain_si is that) or of other signals.
ControllerDynamics MotorControllerOf(const StateSpaceSystem& controller);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_CONTROLLER_H_
