#ifndef ANTENNA_DESIGN_EIGOP_H_
#define ANTENNA_DESIGN_EIGOP_H_

// The minimum-norm eigenvalue-sensitivity iteration of Bodden & Junkins
// (report sections 5.2-5.4, program EIGOP).
//
// Object vector gamma: damped frequencies omega_k = Im lambda_k and damping
// ratios beta_k = -Re lambda_k / |lambda_k| of chosen modes (5.34). Targets
// are reached through N1 homotopy steps alpha = i/N1 (5.64-5.66):
//   beta_k,i = alpha beta_k,obj,  omega_k,i = Im(lambda_k,0) sqrt(1 - beta_k,i^2),
// lambda_k,0 the eigenvalues with the initial displacement gains only. Each
// step is solved by minimum-norm corrections (5.23-5.24)
//   dg = W^-1 S^T (S W^-1 S^T)^-1 dgamma,  S = d gamma / d g (5.54, 5.57, 5.58),
// until sum|dgamma| / sum|gamma_i| < tolerance, at most N2 times.

#include <string>
#include <vector>

#include "design/closed_loop.h"

namespace antenna {

struct EigopOptions {
  /// Oscillatory modes (0-based, by ascending frequency at the start) that
  /// get a damping target.
  std::vector<int> modes = {0, 1, 2, 3};
  /// beta_k,obj for each entry of `modes` (the report: 10 % for all four).
  std::vector<double> damping_ratios = {0.1, 0.1, 0.1, 0.1};
  /// Also target omega_k of those modes by (5.66), as the report does. With
  /// all 8 targets the gain is unique; without, the minimum-norm choice is
  /// made among the gains that reach the damping ratios.
  bool target_frequencies = true;
  int homotopy_steps = 10;         ///< N1 (the report: 10; "typically 10 to 30")
  int max_inner_iterations = 10;   ///< N2 (the listing's N2 = 10)
  double tolerance = 1e-5;         ///< relative error of the listing's CONTROL
  Vector8d weights = Vector8d::Ones();  ///< W = diag(weights) (5.20); the report: W = E
  /// Initial gains, report units (the report's 5.5; (5.67): g3 must not be 0).
  Vector8d initial_gains = (Vector8d() << 0, 0, 0.002, 0, 0, 0.003, 0.003, 0).finished();
  /// S W^-1 S^T with a reciprocal condition number below this is singular.
  double min_rcond = 1e-13;

  static constexpr int kMaxHomotopySteps = 1000;    ///< bound on homotopy_steps
  static constexpr int kMaxInnerIterations = 1000;  ///< bound on max_inner_iterations
  /// Errors name the problem-file key (in `design:`) first.
  bool IsValid(std::string* error) const;
};

enum class EigopTermination {
  kConverged,
  kSingularSensitivity,  ///< S W^-1 S^T could not be solved
  kLostMode,             ///< a tracked mode stopped oscillating or could not be matched
  kNoConvergence,        ///< N2 iterations did not reach the tolerance
};
const char* ToString(EigopTermination t);

/// One homotopy step.
struct EigopStep {
  double alpha = 0.0;
  int iterations = 0;   ///< gain corrections made in this step
  double error = 0.0;   ///< relative error when it ended
  Vector8d gains = Vector8d::Zero();
};

struct EigopSummary {
  EigopTermination termination = EigopTermination::kNoConvergence;
  std::string message;
  Vector8d gains = Vector8d::Zero();  ///< report units; the last iterate on failure
  std::vector<EigopStep> history;
  int iterations = 0;         ///< gain corrections in all
  int eigen_evaluations = 0;  ///< closed-loop eigenproblems solved
  /// The tracked modes' eigenvalues (Im > 0) at the returned gains.
  std::vector<std::complex<double>> eigenvalues;
  std::vector<double> target;    ///< final object vector asked for
  std::vector<double> achieved;  ///< ... and reached

  std::string BriefReport() const;
};

EigopSummary DesignEigop(const DesignPlant& plant, const EigopOptions& options = {});

}  // namespace antenna

#endif  // ANTENNA_DESIGN_EIGOP_H_
