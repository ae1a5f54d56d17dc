#ifndef ANTENNA_DESIGN_KKT_CHECK_H_
#define ANTENNA_DESIGN_KKT_CHECK_H_

// The first-order (Karush-Kuhn-Tucker) conditions of an NlpProblem at a
// point, checked by the engine itself rather than taken from a solver's
// flag. For  min f(x)  s.t.  c_i(x) <= 0,  l <= x <= u  (a maximization is
// min -f), x is a KKT point when it is feasible and
//
//   grad f + sum_i lambda_i grad c_i - sum_j mu_j e_j + sum_j nu_j e_j = 0,
//   lambda, mu, nu >= 0, and a multiplier is 0 unless its row is active.
//
// The multipliers of the active rows and bounds are the non-negative least
// squares fit of -grad f (Lawson and Hanson's active-set NNLS); the
// stationarity residual is what the fit leaves, relative to max(1, |grad
// f|) (the problem's own scaling: the gain designs' variables and objective
// are O(1) at the start, design/formulation.h). At a
// kink of the rows (two sorted rows equal, design/formulation.h) both are
// active and the fit uses both gradients, the conditions of the Clarke
// subdifferential.

#include <string>
#include <vector>

#include "core/option_schema.h"

#include "design/nlp_solver.h"

namespace antenna {

struct KktOptions {
  /// A row with c_i >= -active_tolerance, or a variable within this of a
  /// bound (relative to max(1, |bound|)), is active.
  double active_tolerance = 1e-6;
  /// Satisfied when the largest row is <= feasibility_tolerance and the
  /// stationarity residual <= stationarity_tolerance.
  double feasibility_tolerance = 1e-6;
  double stationarity_tolerance = 1e-4;
  /// Errors name the key (in `design.kkt:`) first.
  bool IsValid(std::string* error) const;
};
/// The keys of `design.kkt:` (core/option_schema.h).
const OptionSchema<KktOptions>& KktOptionSchema();

struct KktReport {
  bool evaluated = false;       ///< false: the functions could not be evaluated at x
  bool satisfied = false;
  double max_violation = 0.0;   ///< max(0, max_i c_i)
  /// max_i c_i (signed; -infinity without rows): how near the nearest row is.
  double largest_row = 0.0;
  /// |grad f + J_A^T lambda|_inf / max(|grad f|_inf, 1): 0 at a KKT point;
  /// |grad f|_inf / max(|grad f|_inf, 1) where no active row or bound
  /// opposes the gradient at all.
  double stationarity = 0.0;
  double gradient_norm = 0.0;   ///< |grad f|_inf
  int active_rows = 0;          ///< active constraint rows
  /// The largest rows c_i, largest first (at most 6): how far the next rows
  /// are from active (a stall at a kink shows as near-equal values).
  std::vector<double> largest_rows;
  int active_bounds = 0;        ///< active bounds
  double largest_multiplier = 0.0;
};

/// The conditions at x. Evaluates the objective (with gradient) and the
/// constraints (with Jacobian) once each.
KktReport CheckKkt(const NlpProblem& problem, const std::vector<double>& x, const KktOptions& options = {});

/// Non-negative least squares: min |A z - b|_2 over z >= 0 (Lawson and
/// Hanson 1974, ch. 23). A is m x n, column-major (Eigen). Exposed for its
/// test.
std::vector<double> NonNegativeLeastSquares(const std::vector<double>& a_column_major, int rows, int cols,
                                            const std::vector<double>& b);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_KKT_CHECK_H_
