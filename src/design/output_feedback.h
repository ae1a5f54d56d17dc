#ifndef ANTENNA_DESIGN_OUTPUT_FEEDBACK_H_
#define ANTENNA_DESIGN_OUTPUT_FEEDBACK_H_

// A plant of any size closed by a controller whose parameters p enter
// linearly in its output, with fixed dynamics,
//
//   plant       E_p z' = A_p z + b_p u,   y = S z (the measured signals)
//   controller  x_k' = A_k x_k + B_k y,   u = -s p^T (P_y y + P_k x_k),
//
// is a static output feedback on the state x = (z, x_k) of the two:
//
//   E x' = A0 x + b u,   u = -s p^T M x,
//   E = diag(E_p, I),  A0 = [[A_p, 0], [B_k S, A_k]],  b = [b_p; 0],
//   M = [P_y S, P_k]                                   (n_p x N),
//
// with s the gain normalisation (m L^3 for the 4-DOF model: p in the
// report's units) and M in the measured signals' own units.
//
// The report's state feedback (5.37) is the case E_p = A, A_p = B0,
// b_p = [0; b], S = I, no controller states, s = m L^3, M = I (p = g in
// the report's units); measured states are M = C_y. So the closed loop
// A_cl(p) = E^-1 (A0 - s b p^T M) and its derivatives
// dA_cl/dp_i = -s E^-1 b M_i have the same rank-one form for every such
// structure, and the eigenvalue sensitivities (5.29) and the torque
// gradients of design/closed_loop_response.h and design/torque_peaks.h
// carry over unchanged, with g . z replaced by p^T M x:
//
//   d lambda_k / d p_i = -s (psi_k^T b) (M phi_k)_i,   psi_k^T E phi_k = 1.
//
// The state feedback's loop evaluates in the same order of operations as
// the 4-DOF routines did before loops existed (s b first, then p^T M = g),
// so its numbers are the same to the last bit.
//
// The controller's states start where the caller puts them; the design
// formulation starts them at 0 when the loop closes (MemberLoop: u(0) is
// then P_y y(0) only, a soft start for a roll-off).
//
// A loop is a value: built once per model, evaluated at many p.

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "linear/eigen_analysis.h"

namespace antenna {

/// Bound on the parameters of a loop: the gradient rows of the torque
/// (TorqueSamples, TorquePeak) are fixed-size up to it, with no heap.
inline constexpr int kMaxLoopParameters = 32;
/// A gradient with respect to p (1 x n_p, n_p <= kMaxLoopParameters).
using ParameterRow = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxLoopParameters>;

/// E x' = A0 x + b u, u = -s p^T M x (the header's comment).
struct OutputFeedbackLoop {
  Eigen::MatrixXd e;   ///< N x N, invertible
  Eigen::MatrixXd a0;  ///< N x N
  Eigen::VectorXd b;   ///< N
  Eigen::MatrixXd m;   ///< n_p x N: u = -s p^T M x
  double scale = 1.0;  ///< s > 0
  /// The names of x: the plant's states, then the controller's.
  std::vector<std::string> states;

  int num_states() const { return static_cast<int>(a0.rows()); }
  int num_parameters() const { return static_cast<int>(m.rows()); }
  /// Sizes consistent, 1 <= n_p <= kMaxLoopParameters, one name per state,
  /// every entry finite.
  bool IsValid(std::string* error) const;
  /// A0 - (s b) (p^T M).
  Eigen::MatrixXd ClosedLoopB(const Eigen::VectorXd& p) const;
  /// A_cl = E^-1 (A0 - s b p^T M): x' = A_cl x.
  Eigen::MatrixXd ClosedLoopMatrix(const Eigen::VectorXd& p) const;
  /// E^-1 b: dA_cl/dp_i = -s (E^-1 b) M_i.
  Eigen::VectorXd InputResponse() const;
  /// p^T M: u = -s (p^T M) x.
  Eigen::RowVectorXd MeasuredGains(const Eigen::VectorXd& p) const;
};

/// The closed-loop eigenvalues of a loop and their gradients in p.
struct LoopEigen {
  ModalAnalysis analysis;       ///< of E x' = (A0 - s b p^T M) x
  Eigen::MatrixXcd gradients;   ///< row k: d lambda_k / d p (analysis order)
};

/// Solves the closed loop at p and the sensitivities (the header's formula).
/// Throws std::invalid_argument for a p of the wrong size, std::runtime_error
/// where the eigenvalue iteration does not converge.
LoopEigen LoopEigenSensitivities(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_OUTPUT_FEEDBACK_H_
