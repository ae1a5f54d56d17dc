#ifndef ANTENNA_DESIGN_FORMULATION_H_
#define ANTENNA_DESIGN_FORMULATION_H_

// Gain design as a nonlinear program with motor-torque limits (the
// formulations the report could not do). Variables x = g (report units,
// 8) and, for the epigraph forms, s. All constraints are c(x) <= 0:
//
//   min_norm:        min 1/2 (g - g_ref)^T W (g - g_ref)
//                    s.t. beta_min - beta_k <= 0 (4 modes), |u(t_i)| - u_max <= 0,
//                    and the optional windows omega_min,k <= omega_k <= omega_max,k
//   max_decay:       max s  s.t. s + Re lambda_k <= 0 (all 8), |u(t_i)| - u_max <= 0
//   min_peak_torque: min s  s.t. |u(t_i)| - s <= 0, beta_min - beta_k <= 0
//
// u(t_i) is the linear closed-loop torque from the post-maneuver state at
// n_t samples on [0, T]; gradients are exact (closed_loop.h,
// closed_loop_response.h). The solver sees scaled variables: g_i = c_i x_i
// with c_i = max(|g_start,i|, 1e-2 max_j |g_start,j|), s in 1/s (decay) or in
// units of u_max (torque); constraints are O(1) (torque / u_max).
// Complex-conjugate eigenvalues give one decay constraint per pair.

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/run_control.h"
#include "design/closed_loop.h"

namespace antenna {

enum class FormulationKind { kMinNorm, kMaxDecay, kMinPeakTorque };

/// How |u(t)| <= U on [0, T] becomes constraint rows.
enum class TorqueConstraint {
  /// Local reduction (design/torque_peaks.h): one row per local maximum of
  /// |u(t)|, refined to the exact peak time, at most max_peaks rows.
  kLocalReduction,
  /// One row per sample and sign (2 x samples rows), the limit lowered by
  /// cos(w_max h / 2) so that it also holds between the samples.
  kSampled,
};
inline constexpr EnumNames<TorqueConstraint, 2> kTorqueConstraintNames{{{
    {TorqueConstraint::kLocalReduction, "local_reduction"},
    {TorqueConstraint::kSampled, "sampled"},
}}};
const char* ToString(FormulationKind kind);

struct FormulationOptions {
  FormulationKind kind = FormulationKind::kMinNorm;
  double min_damping_ratio = 0.1;      ///< beta_min
  double max_torque_Nm = 30.0;         ///< u_max
  Vector8d reference_gains = Vector8d::Zero();  ///< g_ref (min_norm)
  Vector8d weights = Vector8d::Ones();          ///< W = diag (min_norm)
  double horizon_s = 120.0;            ///< T
  /// n_t torque samples on [0, T]: 0.05 s apart by default, 8 per period
  /// of the fastest mode (10 rad/s); the re-check looks 10 times finer.
  int samples = 2401;
  Vector8d initial_deviation = Vector8d::Zero();  ///< z0 (th3 - alpha)
  /// |g_i| <= gain_bound * max_j |g_start_j| (report units): keeps the
  /// search where the closed loop can be evaluated (10: ten times the start).
  double gain_bound = 10.0;
  /// Optional windows on the damped frequencies of the 4 modes [rad/s]
  /// (min_norm and min_peak_torque); 0 and infinity mean no window.
  std::array<double, 4> omega_min_rad_s{0.0, 0.0, 0.0, 0.0};
  std::array<double, 4> omega_max_rad_s{kNoLimit, kNoLimit, kNoLimit, kNoLimit};
  static constexpr double kNoLimit = std::numeric_limits<double>::infinity();
  /// Extra factor on the sampled torque limit (<= 1); the design job lowers
  /// it when the re-check finds a peak between the samples.
  double torque_limit_factor = 1.0;
  TorqueConstraint torque_constraint = TorqueConstraint::kSampled;
  /// Local reduction: at most this many peak rows (the largest |u| first).
  int max_peaks = 40;

  static constexpr double kMaxHorizonS = 1e4;  ///< bound on horizon_s
  static constexpr int kMaxSamples = 20001;    ///< bound on samples
  /// Errors name the problem-file key (in `design:`) first.
  bool IsValid(std::string* error) const;
};

class GainFormulation {
 public:
  GainFormulation(const DesignPlant& plant, const FormulationOptions& options);

  int num_variables() const { return has_slack_ ? 9 : 8; }
  int num_constraints() const;
  /// x for the gains g (s set where the constraints are just met). Fixes the
  /// variable and objective scaling: call it before anything else.
  std::vector<double> StartingPoint(const Vector8d& gains) const;
  std::vector<double> LowerBounds() const;
  std::vector<double> UpperBounds() const;
  Vector8d Gains(const double* x) const;

  /// f(x); grad (size n) if not null. The objective is scaled by its value
  /// at the start (set by StartingPoint) for min_norm.
  double Objective(const double* x, double* grad) const;
  /// c(x) <= 0 (size m); jac row-major m x n if not null.
  void Constraints(const double* x, double* c, double* jac) const;

  /// Evaluations of the closed loop (eigenproblem + torque samples).
  int evaluations() const { return evaluations_; }
  const FormulationOptions& options() const { return options_; }

 private:
  void Evaluate(const double* x, bool gradient) const;

  DesignPlant plant_;
  FormulationOptions options_;
  bool has_slack_;
  mutable double objective_scale_ = 1.0;
  mutable Vector8d variable_scale_ = Vector8d::Ones();
  /// Sampled torques are held to u_max cos(w_max h / 2) (h the sample step,
  /// w_max the fastest closed-loop frequency at the start): a sinusoid of
  /// frequency w_max sampled every h peaks at most 1/cos(w_max h / 2) above
  /// its largest sample, so the limit also holds between the samples.
  mutable double torque_margin_ = 1.0;
  // Cache of the last closed-loop evaluation.
  mutable std::vector<double> cached_x_;
  mutable bool cached_gradient_ = false;
  mutable std::vector<double> c_;
  mutable std::vector<double> jac_;
  mutable int evaluations_ = 0;
};

/// How a solver run ended, in the solver's own terms mapped to three cases.
enum class SolverEnding {
  kConverged,        ///< its convergence criterion was met (NLopt SUCCESS/FTOL/XTOL/STOPVAL, Ipopt Solve_Succeeded/Acceptable)
  kBudgetExhausted,  ///< evaluation, iteration or time cap
  kFailed,           ///< any other ending (errors, infeasibility, roundoff)
};

/// Result of one solver run on a GainFormulation.
struct OptimizationResult {
  std::string solver;
  SolverEnding ending = SolverEnding::kFailed;
  bool solver_success = false;  ///< ending == kConverged; re-checked by the caller
  std::string termination;      ///< the solver's own code
  std::vector<double> x;
  double objective = 0.0;
  int iterations = 0;           ///< solver iterations (NLopt: evaluations)
  int evaluations = 0;          ///< closed-loop evaluations
};

struct SolverOptions {
  std::string algorithm = "LD_SLSQP";  ///< NLopt name, or "ipopt"
  double relative_tolerance = 1e-8;
  int max_evaluations = 3000;
  double max_time_s = 60.0;
  /// Set by the design job, not from YAML: progress and the time limit
  /// (NLopt is stopped when it passes). Null: neither.
  const RunControl* control = nullptr;

  static constexpr int kMaxEvaluations = 1000000;  ///< bound on max_evaluations
  /// Errors name the problem-file key (in `design:`) first: solver,
  /// solver_tolerance, max_evaluations, max_time_s.
  bool IsValid(std::string* error) const;
};

/// NLopt by algorithm name (LD_SLSQP, LD_MMA, LN_COBYLA, AUGLAG = LD_AUGLAG
/// with LD_MMA inside). Throws std::invalid_argument for an unknown name.
OptimizationResult SolveWithNlopt(const GainFormulation& f, const std::vector<double>& x0,
                                  const SolverOptions& options);

/// Ipopt through its TNLP interface: exact first derivatives, limited-memory
/// Hessian, the sampled torque bounds as constraints.
OptimizationResult SolveWithIpopt(const GainFormulation& f, const std::vector<double>& x0,
                                  const SolverOptions& options);

/// True for the NLopt algorithm names SolveWithNlopt accepts.
bool IsKnownNloptAlgorithm(const std::string& name);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_FORMULATION_H_
