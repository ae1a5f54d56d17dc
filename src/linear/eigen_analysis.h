#ifndef ANTENNA_LINEAR_EIGEN_ANALYSIS_H_
#define ANTENNA_LINEAR_EIGEN_ANALYSIS_H_

// Eigenanalysis of a first-order system A z' = B z (sections 4.3, 5.2):
// eigenvalues, right and left eigenvectors, and their grouping into modes.

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace antenna {

/// What a mode is.
enum class ModeKind {
  kOscillatory,  ///< A complex-conjugate pair.
  kRigidBody,    ///< A pair of real eigenvalues at least one of which is zero.
  kReal,         ///< A pair of real, non-zero eigenvalues (overdamped).
};

const char* ToString(ModeKind kind);

/// One mode: a conjugate pair, or a pair of real eigenvalues.
struct Mode {
  ModeKind kind = ModeKind::kOscillatory;
  /// Damped natural frequency Im(lambda) [rad/s] (5.32); 0 for real modes.
  double omega_rad_s = 0.0;
  /// Undamped natural frequency |lambda| [rad/s] (5.33); 0 for rigid bodies.
  double natural_frequency_rad_s = 0.0;
  /// beta = -Re(lambda) / |lambda| (5.56). A rigid-body mode has no
  /// restoring force: 0 here, and kind says why; a real mode has 1.
  double damping_ratio = 0.0;
  /// The representative eigenvalue: the one with Im > 0, or for a real mode
  /// the one nearest zero.
  std::complex<double> eigenvalue;
  /// Indices into ModalAnalysis::eigenvalues of both members.
  int index = -1, partner_index = -1;
  /// Displacement part of the right eigenvector (first n/2 entries),
  /// scaled so its largest entry is 1 (report's convention, 4.4.2).
  Eigen::VectorXcd shape;
};

/// The eigensolution of lambda A phi = B phi (4.22).
struct ModalAnalysis {
  /// All eigenvalues, sorted by imaginary part, then real part.
  Eigen::VectorXcd eigenvalues;
  /// Right eigenvectors phi_k (columns), in the same order.
  Eigen::MatrixXcd right;
  /// Left eigenvectors psi_k (columns), lambda A^T psi = B^T psi (5.12.L),
  /// normalised psi_k^T A phi_k = 1 (5.13.1) where `normalized[k]`.
  Eigen::MatrixXcd left;
  /// False where psi^T A phi vanishes (a defective eigenvalue, e.g. the
  /// double zero of a free rigid-body mode): no normalisation exists there.
  std::vector<bool> normalized;
  /// |lambda| below this counts as zero (a rigid-body eigenvalue).
  double zero_tolerance = 0.0;
  /// Modes by ascending frequency (rigid-body and real modes first).
  std::vector<Mode> modes;
  /// Sum of all eigenvalues' real parts = trace(A^-1 B).
  double real_part_sum = 0.0;
};

/// Options of AnalyzeModes.
struct EigenAnalysisOptions {
  /// |lambda| <= zero_tolerance_relative * max(1, max |lambda|) is a zero
  /// eigenvalue. A defective double zero is computed only to about
  /// sqrt(machine epsilon) times the norm of A^-1 B, hence this size.
  double zero_tolerance_relative = 1e-6;
  /// Below this reciprocal condition number of the right-eigenvector matrix
  /// the left vectors are not taken from its inverse but solved separately.
  double min_eigenvector_rcond = 1e-10;

  bool IsValid(std::string* error) const;
};

/// beta = -Re(lambda) / |lambda| (5.56): the damping ratio of a complex
/// eigenvalue (1 for a negative real one, -1 for a positive one).
inline double DampingRatio(std::complex<double> lambda) { return -lambda.real() / std::abs(lambda); }

/// d omega / dp and d beta / dp of one eigenvalue from its gradient
/// dl = d lambda / dp (a row, of any length; (5.57), (5.58)):
/// omega = Im lambda, beta = -Re lambda / |lambda|.
template <typename Derived>
Eigen::Matrix<double, 1, Derived::ColsAtCompileTime> OmegaGradient(const Eigen::MatrixBase<Derived>& dl) {
  return dl.imag();
}
template <typename Derived>
Eigen::Matrix<double, 1, Derived::ColsAtCompileTime> DampingRatioGradient(std::complex<double> lambda,
                                                                         const Eigen::MatrixBase<Derived>& dl) {
  const double re = lambda.real(), im = lambda.imag(), r2 = re * re + im * im;
  // (5.58): [Re (Re Re' + Im Im') - Re' (Re^2 + Im^2)] / (Re^2 + Im^2)^(3/2)
  return (re * (re * dl.real() + im * dl.imag()) - dl.real() * r2) / std::pow(r2, 1.5);
}

/// The least damping ratio of the complex eigenvalues among `eigenvalues`
/// (those with Im lambda != 0), 1 if there is none (real modes count as
/// damped): what the Monte Carlo members and the robust design's members
/// report.
template <typename Range>
double LeastDampingRatio(const Range& eigenvalues) {
  double least = 1.0;
  for (const std::complex<double>& l : eigenvalues)
    if (l.imag() != 0.0) least = std::min(least, DampingRatio(l));
  return least;
}

/// Indices into a.eigenvalues of the oscillatory eigenvalues with
/// Im lambda > a.zero_tolerance, by ascending frequency: one per
/// oscillatory mode (the gain designers' "mode k").
std::vector<int> OscillatoryByFrequency(const ModalAnalysis& a);

/// Solves lambda A phi = B phi for square A (invertible), B of equal size.
/// Of an odd size (a plant with a controller's states, design/output_feedback.h)
/// one real eigenvalue is in no mode; the shapes are the first n/2 entries.
/// Throws std::invalid_argument on mismatched sizes or a singular A.
ModalAnalysis AnalyzeModes(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                           const EigenAnalysisOptions& options = {});

}  // namespace antenna

#endif  // ANTENNA_LINEAR_EIGEN_ANALYSIS_H_
