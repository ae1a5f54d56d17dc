#ifndef ANTENNA_FE_SPARSE_MODES_H_
#define ANTENNA_FE_SPARSE_MODES_H_

// The lowest modes of a sparse structure, K phi = omega^2 M phi, by
// shift-invert Lanczos (Spectra's SymGEigsShiftSolver) on the
// factorization of K - sigma M by SuiteSparse CHOLMOD (Eigen's
// CholmodSupport). The default shift is negative, so K - sigma M is positive
// definite even when K is singular (a rigid-body mode: the free gimbal) and
// the supernodal Cholesky factor applies; a shift >= 0 uses CHOLMOD's
// simplicial LDL^T, which also factors an indefinite K - sigma M.

#include <string>

#include <Eigen/Core>

#include "core/enum_names.h"
#include "core/run_control.h"
#include "fe/beam.h"

namespace antenna {

/// Bound on the number of modes asked for.
inline constexpr int kMaxSparseModes = 1000;

struct SparseModesOptions {
  /// Number of modes, 1..kMaxSparseModes and below the model's size.
  int modes = 20;
  /// sigma [rad^2/s^2]: the modes nearest to it converge first. Must not be an
  /// eigenvalue (the factorization of K - sigma M is then singular).
  double shift_rad2_per_s2 = -1.0;
  /// Lanczos basis size; 0 means max(2 modes + 1, modes + 20), capped at the
  /// model's size.
  int subspace = 0;
  int max_iterations = 1000;  ///< restarts, 1..100000
  double tolerance = 1e-12;   ///< Spectra's relative Ritz tolerance, (0, 1e-3]
  /// The time limit, checked at every Lanczos step (throws
  /// TimeLimitReached); null: none.
  const RunControl* control = nullptr;

  /// Errors name the field (modes, shift_rad2_per_s2, ...).
  bool IsValid(std::string* error) const;
};

/// How the solve ended.
enum class SparseModesTermination {
  kConverged,
  kNotConverged,     ///< max_iterations reached before `modes` converged
  kShiftSingular,    ///< K - sigma M could not be factored: sigma is (at) an eigenvalue
  kNumericalIssue,   ///< Spectra reported a numerical failure
};
inline constexpr EnumNames<SparseModesTermination, 4> kSparseModesTerminationNames{{{
    {SparseModesTermination::kConverged, "converged"},
    {SparseModesTermination::kNotConverged, "not_converged"},
    {SparseModesTermination::kShiftSingular, "shift_singular"},
    {SparseModesTermination::kNumericalIssue, "numerical_issue"},
}}};
inline const char* ToString(SparseModesTermination t) { return kSparseModesTerminationNames.Name(t); }

struct SparseModes {
  SparseModesTermination termination = SparseModesTermination::kNumericalIssue;
  /// omega^2 [rad^2/s^2], ascending (size `modes` when converged).
  Eigen::VectorXd eigenvalues;
  /// Mode shapes as columns (N x modes), phi^T M phi = I, the sign fixed so
  /// that the largest-magnitude component is positive.
  Eigen::MatrixXd vectors;
  int iterations = 0;   ///< Lanczos restarts
  int operations = 0;   ///< solves with the factor
  /// max_k ||K phi_k - omega_k^2 M phi_k|| / ((||K||_1 + omega_k^2 ||M||_1) ||phi_k||).
  double max_relative_residual = 0.0;
  double factor_seconds = 0.0;  ///< CHOLMOD analysis and factorization
  double solve_seconds = 0.0;   ///< the Lanczos iteration

  bool success() const { return termination == SparseModesTermination::kConverged; }
};

/// The `options.modes` eigenpairs of K phi = omega^2 M phi nearest the
/// shift. K and M: N x N, symmetric (both triangles), M positive definite.
/// Throws std::invalid_argument for sizes that do not match or options that
/// fail IsValid or ask for modes >= N.
SparseModes LowestModes(const SparseMatrixd& stiffness, const SparseMatrixd& mass,
                        const SparseModesOptions& options);

}  // namespace antenna

#endif  // ANTENNA_FE_SPARSE_MODES_H_
