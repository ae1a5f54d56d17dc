#ifndef ANTENNA_DESIGN_FORMULATION_H_
#define ANTENNA_DESIGN_FORMULATION_H_

// Gain design as a nonlinear program with motor-torque limits (the
// formulations the report could not do). Variables x = g (report units,
// 8) and, for the epigraph forms, s. All constraints are c(x) <= 0:
//
//   min_norm:        min 1/2 (g - g_ref)^T W (g - g_ref)
//                    s.t. decay, damping, windows, torque <= u_max
//   max_decay:       max s  s.t. Re lambda_k + s <= 0 (all 8), torque <= u_max
//   min_peak_torque: min s  s.t. torque <= s u_max, decay, damping, windows
//
// Each formulation is its objective and the constraint blocks it uses
// (FormulationBlocks); the blocks are:
//
//   decay    8 rows for Re lambda_k + sigma <= 0 on all eight eigenvalues
//            (sigma = s for max_decay, else sigma_min), as the coefficients
//            of one quadratic factor per pair y_i, y_j of y = lambda + sigma
//            (a conjugate pair, or two real eigenvalues adjacent in value):
//            4 rows Re(y_i + y_j)/2 <= 0 and 4 rows -Re(y_i y_j) <= 0, which
//            hold together exactly when both roots have Re y <= 0, and are
//            smooth where a pair coalesces and turns real;
//   damping  4 rows: beta_min - beta_k <= 0, the oscillatory modes (a mode
//            that no longer oscillates counts as beta = 1);
//   windows  8 rows: omega_min,k - omega_k <= 0, omega_k - omega_max,k <= 0
//            for the k-th mode by frequency (a side without a window is -1);
//   torque   local reduction: log(|u(t_k*)| / u_max) - log(1 or s) <= 0 at
//            the local maxima of |u| (design/torque_peaks.h), at most
//            max_peaks rows; or sampled: (+-u(t_i) - U) / u_max <= 0; or
//            aggregated: one Kreisselmeier-Steinhauser row over the peaks.
//
// The decay rows (each kind), the damping rows and the torque peaks are
// sorted by value, largest first: the k-th largest of continuous functions
// is continuous, so a row does not jump when two eigenvalues or two peaks
// change places. Rows
// that keep their meaning matter to Ipopt (one slack per row) and to the
// quasi-Newton updates of SLSQP (design/gain-design.md).
//
// u(t) is the linear closed-loop torque from the post-maneuver state z0;
// gradients are exact (closed_loop.h, closed_loop_response.h,
// torque_peaks.h). The solver sees scaled variables: g_i = c_i x_i with
// c_i = max(|g_start,i|, 1e-2 max_j |g_start,j|), fixed by the constructor;
// s is in 1/s (decay) or in units of u_max (torque).

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "design/closed_loop.h"

namespace antenna {

enum class FormulationKind { kMinNorm, kMaxDecay, kMinPeakTorque };
inline constexpr EnumNames<FormulationKind, 3> kFormulationKindNames{{{
    {FormulationKind::kMinNorm, "min_norm"},
    {FormulationKind::kMaxDecay, "max_decay"},
    {FormulationKind::kMinPeakTorque, "min_peak_torque"},
}}};
inline const char* ToString(FormulationKind kind) { return kFormulationKindNames.Name(kind); }
/// The formulation of an optimization method's name (design.method);
/// throws std::invalid_argument for a name that is not one (eigop is not
/// an optimization): never a silent default.
FormulationKind FormulationKindOf(const std::string& method);

/// How |u(t)| <= U on [0, T] becomes constraint rows.
enum class TorqueConstraint {
  /// Local reduction (design/torque_peaks.h): one row per local maximum of
  /// |u(t)|, refined to the exact peak time, at most max_peaks rows.
  kLocalReduction,
  /// One row per sample and sign (2 x samples rows), the limit lowered by
  /// cos(w_max h / 2) so that it also holds between the samples.
  kSampled,
  /// One row: the Kreisselmeier-Steinhauser aggregate of the local-reduction
  /// rows p_k, KS = max p + (1/rho) log sum exp(rho (p_k - max p)): smooth
  /// where peaks cross, and above max p by at most log(rows)/rho.
  kAggregated,
};
inline constexpr EnumNames<TorqueConstraint, 3> kTorqueConstraintNames{{{
    {TorqueConstraint::kLocalReduction, "local_reduction"},
    {TorqueConstraint::kSampled, "sampled"},
    {TorqueConstraint::kAggregated, "aggregated"},
}}};

/// The constraint blocks (see the file comment), in row order.
enum class ConstraintBlock { kDecay, kDamping, kWindows, kTorque };

struct FormulationOptions {
  FormulationKind kind = FormulationKind::kMinNorm;
  double min_damping_ratio = 0.1;      ///< beta_min
  /// sigma_min (min_norm, min_peak_torque): every eigenvalue has
  /// Re lambda <= -sigma_min, so that a mode that turned real (beta = 1 by
  /// definition) still decays. 0.01 1/s: 1/e in 100 s, below the 0.024 1/s
  /// that 10 % damping gives the slowest mode.
  double min_decay_rate_per_s = 0.01;
  double max_torque_Nm = 30.0;         ///< u_max
  Vector8d reference_gains = Vector8d::Zero();  ///< g_ref (min_norm)
  Vector8d weights = Vector8d::Ones();          ///< W = diag (min_norm)
  double horizon_s = 120.0;            ///< T
  /// n_t torque samples on [0, T] (the local-reduction coarse grid): 0.05 s
  /// apart by default, 8 per period of the fastest mode (15 rad/s); the
  /// re-check looks 10 times finer.
  int samples = 2401;
  Vector8d initial_deviation = Vector8d::Zero();  ///< z0 (th3 - alpha)
  /// |g_i| <= gain_bound * max_j |g_start_j| (report units): a documented
  /// choice of the search box (10: ten times the start), see
  /// design/gain-design.md for what a wider box buys.
  double gain_bound = 10.0;
  /// Optional windows on the damped frequencies of the 4 modes [rad/s]
  /// (min_norm and min_peak_torque); 0 and infinity mean no window.
  std::array<double, 4> omega_min_rad_s{0.0, 0.0, 0.0, 0.0};
  std::array<double, 4> omega_max_rad_s{kNoLimit, kNoLimit, kNoLimit, kNoLimit};
  static constexpr double kNoLimit = std::numeric_limits<double>::infinity();
  /// Extra factor on the torque limit (<= 1); the design job lowers it when
  /// the re-check finds a peak above the limit between the samples.
  double torque_limit_factor = 1.0;
  TorqueConstraint torque_constraint = TorqueConstraint::kLocalReduction;
  /// Local reduction: at most this many peak rows (the largest |u| first).
  int max_peaks = 40;
  /// rho of the aggregated form (in units of 1 / log(|u| / u_max)): two
  /// equal peaks are held 100 log(2) / rho % below the limit (0.35 % at 200).
  double aggregation_rho = 200.0;

  static constexpr double kMaxHorizonS = 1e4;  ///< bound on horizon_s
  static constexpr int kMaxSamples = 20001;    ///< bound on samples
  /// Errors name the problem-file key (in `design:`) first.
  bool IsValid(std::string* error) const;
};

/// The blocks a formulation uses (its "factory": one table, one place).
std::vector<ConstraintBlock> FormulationBlocks(FormulationKind kind);

/// The last closed-loop evaluation, kept between the solver's calls for
/// f, c and the Jacobian at one x. One per solver run: a GainFormulation is
/// const and may be shared by threads, a workspace may not.
struct FormulationWorkspace {
  std::vector<double> x;
  bool has_gradient = false;
  std::vector<double> c;
  std::vector<double> jac;  ///< row-major m x n
  int evaluations = 0;      ///< closed-loop evaluations (eigenproblem + torque)
  /// True when the last x could not be evaluated (the closed loop has no
  /// eigendecomposition there); `c` is then a step-back signal (see
  /// GainFormulation::Constraints).
  bool failed = false;
};

/// One model of a multi-model (robust) design. Its rows are the
/// formulation's blocks on this plant, from its own post-maneuver state; the
/// gains are the same physical controller on every member, so every
/// member's plant uses the nominal model's m L^3 (`normalization_kgm2`) and
/// g is in the nominal model's report units.
struct FormulationMember {
  DesignPlant plant;
  Vector8d initial_deviation = Vector8d::Zero();  ///< z0 of this member (th3 - alpha)
  /// w on the epigraph variable: max_decay asks Re lambda + w s <= 0 of
  /// this member (w < 1 asks it less decay), min_peak_torque w |u| <= s u_max.
  /// w = 0 makes a constraint member: it takes no part in the objective and
  /// carries only Re lambda + constraint_decay_rate_per_s <= 0 and
  /// |u| <= u_max (no damping or window rows), whatever the kind. min_norm
  /// uses w only to tell the two apart.
  double weight = 1.0;
  /// sigma of a constraint member (w = 0); 0 asks stability only.
  double constraint_decay_rate_per_s = 0.0;
};

class GainFormulation {
 public:
  /// Fixes the variable scaling, the objective scaling (min_norm) and the
  /// sampled-torque margin from `start_gains` (report units). Throws
  /// std::invalid_argument for invalid options.
  GainFormulation(const DesignPlant& plant, const FormulationOptions& options, const Vector8d& start_gains);
  /// The multi-model problem (the robust formulations of design/robust.md):
  /// the rows of every member one after the other, the objective shared:
  /// max_decay maximizes the worst member's weighted decay, min_peak_torque
  /// minimizes the worst weighted peak, min_norm keeps every member's
  /// decay, damping, windows and torque. `options.initial_deviation` is not
  /// used (each member has its own). At least one member; each weight in
  /// [0, 1e3], and for max_decay and min_peak_torque at least one above 0.
  GainFormulation(std::vector<FormulationMember> members, const FormulationOptions& options,
                  const Vector8d& start_gains);

  int num_variables() const { return has_slack_ ? 9 : 8; }
  int num_constraints() const { return num_constraints_; }
  int num_members() const { return static_cast<int>(members_.size()); }
  /// Member k's rows are [k rows_per_member(), (k + 1) rows_per_member()).
  int rows_per_member() const { return rows_per_member_; }
  /// The scaled start: x for the start gains, s where the constraints are
  /// just met.
  const std::vector<double>& StartingPoint() const { return start_; }
  /// x with the epigraph variable s set where the rows are just met by the
  /// gains of x (the slowest weighted decay for max_decay, the largest
  /// weighted peak for min_peak_torque, as at the start); x itself for
  /// min_norm. Throws where the closed loop has no eigendecomposition.
  std::vector<double> WithTightSlack(const double* x) const;
  std::vector<double> LowerBounds() const;
  std::vector<double> UpperBounds() const;
  Vector8d Gains(const double* x) const;

  /// f(x) (size n); grad if not null. min_norm is scaled by its value at the
  /// start.
  double Objective(const double* x, double* grad) const;
  /// c(x) <= 0 (size m); jac row-major m x n if not null. Where the closed
  /// loop cannot be evaluated, every row is +1 without gradient (the
  /// solvers then shorten the step; Ipopt is told the point is invalid).
  void Constraints(const double* x, double* c, double* jac, FormulationWorkspace* w) const;

  const FormulationOptions& options() const { return options_; }

 private:
  void Evaluate(const double* x, bool gradient, FormulationWorkspace* w) const;
  double TightSlack(const Vector8d& gains) const;

  std::vector<FormulationMember> members_;
  FormulationOptions options_;
  int rows_per_member_ = 0;
  std::vector<ConstraintBlock> blocks_;
  bool has_slack_ = false;
  int num_constraints_ = 0;
  double objective_scale_ = 1.0;
  Vector8d variable_scale_ = Vector8d::Ones();
  /// Sampled torques are held to u_max cos(w_max h / 2) (h the sample step,
  /// w_max the fastest closed-loop frequency at the start): a sinusoid of
  /// frequency w_max sampled every h peaks at most 1/cos(w_max h / 2) above
  /// its largest sample, so the limit also holds between the samples.
  std::vector<double> torque_margin_;  ///< per member
  std::vector<double> start_;
};

}  // namespace antenna

#endif  // ANTENNA_DESIGN_FORMULATION_H_
