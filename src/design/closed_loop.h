#ifndef ANTENNA_DESIGN_CLOSED_LOOP_H_
#define ANTENNA_DESIGN_CLOSED_LOOP_H_

// The closed loop of section 5.3 and its first-order eigenvalue
// sensitivities (5.29), shared by every gain designer.
//
//   u = -m L^3 g . z,  z = (dq, dq'),  g in the report's normalised units (5.37)
//   A z' = B(g) z,     B(g) = B0 - m L^3 [0; b] g^T   (5.49 for b = (0, -1, 1, 0))
//   d lambda_k / d g_l = psi_k^T (dB/dg_l) phi_k = -m L^3 (psi_k^T [0; b]) phi_k(l)
//   with psi_k^T A phi_k = 1 (5.13, 5.60; dA/dg = 0).

#include <complex>

#include <Eigen/Core>

#include "design/output_feedback.h"
#include "linear/eigen_analysis.h"
#include "linear/linearization.h"

namespace antenna {

using Vector8d = Eigen::Matrix<double, 8, 1>;
using Matrix8d = Eigen::Matrix<double, 8, 8>;

/// Bound on every gain in the report's units (5.37): 150 times the largest
/// of the report's own design (0.064). SI gains typed as report units
/// (m L^3 = 3.6e6 times larger) land far beyond it.
inline constexpr double kMaxGainReportUnits = 10.0;

/// The plant of a design: the linearized system and the gain normalisation.
struct DesignPlant {
  LinearizedSystem system;
  double normalization_kgm2 = 1.0;  ///< m L^3: k_SI = m L^3 g

  Matrix8d A() const { return system.FirstOrderA(); }
  /// B(g) for gains in report units.
  Matrix8d ClosedLoopB(const Vector8d& gains) const;
  /// A^-1 B(g): the closed-loop state matrix, z' = A_cl z.
  Matrix8d ClosedLoopMatrix(const Vector8d& gains) const;
  /// dB/dg_l = -m L^3 [0; b] e_l^T, the same for every l up to the column.
  Vector8d InputColumn() const { return system.FirstOrderInput(); }
  /// The state feedback u = -m L^3 g . z as an output-feedback loop
  /// (design/output_feedback.h): E = A, A0 = B0, b = [0; b], M = I, s = m L^3,
  /// p = g; the states named DesignStateNames().
  OutputFeedbackLoop StateFeedbackLoop() const;
};

/// Eigenvalues of the closed loop and their gradients with respect to g.
struct ClosedLoopEigen {
  ModalAnalysis analysis;
  /// Row k: d lambda_k / d g (1x8), eigenvalues in analysis order.
  Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 8> gradients;
};

/// Solves the closed loop at `gains` and the sensitivities (5.29)/(5.60).
ClosedLoopEigen ClosedLoopEigenSensitivities(const DesignPlant& plant, const Vector8d& gains);

/// The eight closed-loop eigenvalues only (no vectors), in the
/// eigensolver's order: the cheap path of a Monte Carlo member. Throws
/// std::runtime_error if the eigenvalue iteration does not converge.
Eigen::Matrix<std::complex<double>, 8, 1> ClosedLoopEigenvalues(const DesignPlant& plant, const Vector8d& gains);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_CLOSED_LOOP_H_
