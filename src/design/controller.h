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
// no controller states, D_k = -m L^3 g^T with p = g in the report's units.
// Every design summary writes its controller this way
// (kinds/kind_support.h: ControllerJson).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "design/closed_loop.h"

namespace antenna {

/// x' = A x + B y, u = C x + D y with named states, inputs and outputs.
struct StateSpaceSystem {
  Eigen::MatrixXd a, b, c, d;
  std::vector<std::string> states, inputs, outputs;
  int num_states() const { return static_cast<int>(a.rows()); }
  int num_inputs() const { return static_cast<int>(b.cols()); }
  int num_outputs() const { return static_cast<int>(c.rows()); }
  /// Sizes consistent (A n x n, B n x m, C p x n, D p x m, one name each),
  /// every entry finite.
  bool IsValid(std::string* error) const;
};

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

/// u = -m L^3 g^T z, all 8 states measured (5.37); p = g [report units].
class StateFeedbackStructure final : public ControllerStructure {
 public:
  explicit StateFeedbackStructure(double normalization_kgm2) : normalization_kgm2_(normalization_kgm2) {}
  const char* name() const override { return "state_feedback"; }
  int num_parameters() const override { return 8; }
  std::vector<std::string> parameter_names() const override;
  StateSpaceSystem Realize(const Eigen::VectorXd& p) const override;
  StateSpaceSystem Derivative(const Eigen::VectorXd& p, int i) const override;

 private:
  double normalization_kgm2_;
};

/// The state feedback of SI gains k (u = -k^T z) as a system.
StateSpaceSystem StateFeedbackController(const Vector8d& gains_si);

/// The closed loop of the plant's first-order form A z' = B0 z + [0; b] u
/// with a controller measuring all 8 states (its inputs DesignStateNames(),
/// one output, the torque): the state matrix of (z, x_k),
///   [[A^-1 (B0 + [0; b] D_k), A^-1 [0; b] C_k], [B_k, A_k]].
/// Throws std::invalid_argument for a controller of other signals.
Eigen::MatrixXd ClosedLoopStateMatrix(const DesignPlant& plant, const StateSpaceSystem& controller);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_CONTROLLER_H_
