#ifndef ANTENNA_DESIGN_CLOSED_LOOP_RESPONSE_H_
#define ANTENNA_DESIGN_CLOSED_LOOP_RESPONSE_H_

// The closed-loop linear response x(t) = exp(A_cl t) x0 and the motor torque
// u(t) = -s p^T M x(t) of an output-feedback loop (design/output_feedback.h;
// the report's state feedback: u = -m L^3 g . z) at uniform sample times,
// with the exact gradient in p.
//
// One step Phi = exp(A_cl h) propagates x_{i+1} = Phi x_i. Its derivative
// with respect to p_l is the upper-right block of the block-triangular
// exponential (Van Loan 1978)
//   exp([[A_cl, E_l], [0, A_cl]] h) = [[Phi, dPhi/dp_l], [0, Phi]],
//   E_l = dA_cl/dp_l = -s d M_l,  d = E^-1 b,
// so dx_{i+1} = dPhi x_i + Phi dx_i, and du/dp_l = -s M_l x - s p^T M dx/dp_l.
// Scaling-and-squaring Pade exponentials (Eigen): no eigendecomposition, so
// a nearly defective closed loop is handled as well as any other. An
// 8-state loop runs on fixed-size matrices.

#include <vector>

#include <Eigen/Core>

#include "design/closed_loop.h"
#include "design/output_feedback.h"

namespace antenna {

struct TorqueSamples {
  std::vector<double> t;
  std::vector<double> torque_Nm;
  /// Row i: du(t_i)/dp (for the state feedback p = g, report units), only
  /// if requested.
  std::vector<ParameterRow> gradient;
};

/// u(t_i) for t_i = i T/(n-1), i = 0..n-1, and (if with_gradient) du/dp,
/// from x(0) = x0 (size N). Throws std::invalid_argument for an invalid
/// loop or sizes that do not match.
TorqueSamples LoopTorque(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p, const Eigen::VectorXd& x0,
                         double horizon_s, int samples, bool with_gradient);

/// The state feedback of the 4-DOF plant: LoopTorque(plant.StateFeedbackLoop(), g, z0, ...).
TorqueSamples ClosedLoopTorque(const DesignPlant& plant, const Vector8d& gains,
                               const Vector8d& z0, double horizon_s, int samples,
                               bool with_gradient);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_CLOSED_LOOP_RESPONSE_H_
