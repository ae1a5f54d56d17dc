#ifndef ANTENNA_DESIGN_CLOSED_LOOP_RESPONSE_H_
#define ANTENNA_DESIGN_CLOSED_LOOP_RESPONSE_H_

// The closed-loop linear response z(t) = exp(A_cl t) z0 and the motor torque
// u(t) = -m L^3 g . z(t) at uniform sample times, with the exact gradient.
//
// One step Phi = exp(A_cl h) propagates z_{i+1} = Phi z_i. Its derivative
// with respect to g_l is the upper-right block of the block-triangular
// exponential (Van Loan 1978)
//   exp([[A_cl, E_l], [0, A_cl]] h) = [[Phi, dPhi/dg_l], [0, Phi]],
//   E_l = dA_cl/dg_l = -N d e_l^T,  d = A^-1 [0; b],  N = m L^3,
// so dz_{i+1} = dPhi z_i + Phi dz_i, and du/dg_l = -N z_l - N g . dz/dg_l.
// Scaling-and-squaring Pade exponentials (Eigen): no eigendecomposition, so
// a nearly defective closed loop is handled as well as any other.

#include <vector>

#include <Eigen/Core>

#include "design/closed_loop.h"

namespace antenna {

struct TorqueSamples {
  std::vector<double> t;
  std::vector<double> torque_Nm;
  /// Row i: du(t_i)/dg (report units), only if requested.
  std::vector<Eigen::Matrix<double, 1, 8>> gradient;

};

/// u(t_i) for t_i = i T/(n-1), i = 0..n-1, and (if with_gradient) du/dg.
TorqueSamples ClosedLoopTorque(const DesignPlant& plant, const Vector8d& gains,
                               const Vector8d& z0, double horizon_s, int samples,
                               bool with_gradient);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_CLOSED_LOOP_RESPONSE_H_
