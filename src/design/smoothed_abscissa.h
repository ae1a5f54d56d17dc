#ifndef ANTENNA_DESIGN_SMOOTHED_ABSCISSA_H_
#define ANTENNA_DESIGN_SMOOTHED_ABSCISSA_H_

// The smoothed spectral abscissa (Vanbiervliet, Vandereycken, Michiels,
// Vandewalle and Diehl, "The smoothed spectral abscissa for robust
// stability optimization", SIAM J. Optim. 20 (2009) 156-171): for a real
// square A and epsilon > 0, the s > alpha(A) at which
//
//   integral_0^inf |exp((A - s I) t)|_F^2 dt = trace P(s) = 1 / epsilon,
//   (A - s I)^T P + P (A - s I) = -I.
//
// It lies above the spectral abscissa alpha(A) = max Re lambda (trace P is
// infinite at s = alpha), tends to it as epsilon -> 0, and, unlike alpha,
// is smooth in A wherever it is defined (alpha is not even Lipschitz at a
// defective multiple eigenvalue, where maximizing the decay rate drives the
// closed loop: design/gain-design.md). Its gradient is
//
//   d s / d A = P Q / trace(P Q),   (A - s I) Q + Q (A - s I)^T = -I.
//
// The Lyapunov equations are solved by Bartels-Stewart (SLICOT's SB03MY)
// on one real Schur form of A (LAPACK's DGEES), which every s shares:
// O(n^3) per s after one O(n^3) factorisation (it was an n^2 x n^2 LU of
// the Kronecker form, O(n^6), before).

#include <Eigen/Core>

namespace antenna {

struct SmoothedAbscissa {
  bool ok = false;        ///< false: A not finite, or the root not bracketed
  double value = 0.0;     ///< s [units of A, 1/s for a state matrix]
  double abscissa = 0.0;  ///< alpha(A), below value
  Eigen::MatrixXd gradient;  ///< d s / d A (n x n)
  int iterations = 0;     ///< root-finding iterations
};

/// The smoothed abscissa of `a` for `epsilon` in (0, 1e6] (units of 1/A's
/// unit of time: trace P = 1/epsilon); the gradient if `with_gradient`.
/// Throws std::invalid_argument for a non-square a or epsilon out of range.
SmoothedAbscissa SmoothedSpectralAbscissa(const Eigen::MatrixXd& a, double epsilon, bool with_gradient);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_SMOOTHED_ABSCISSA_H_
