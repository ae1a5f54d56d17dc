#ifndef ANTENNA_DESIGN_FORMULATION_H_
#define ANTENNA_DESIGN_FORMULATION_H_

// Gain design as a nonlinear program with motor-torque limits (the
// formulations the report could not do). Variables x: the parameters p of
// the controller structure (design/controller_registry.h: the 8 gains of
// the state feedback, or those of the measured states; g = C_y^T p, report
// units), scaled, and, for the epigraph forms, s. All constraints are
// c(x) <= 0.
//
// A formulation composes one objective (design/objective.h) and the
// constraint blocks it lists (design/constraint_block.h), both found by name
// in the registry (design/formulation_registry.h):
//
//   min_norm:        min 1/2 (g - g_ref)^T W (g - g_ref)
//                    s.t. decay, damping, windows, torque <= u_max
//   max_decay:       max s  s.t. Re lambda_k + s <= 0 (all 8), torque <= u_max
//   min_peak_torque: min s  s.t. torque <= s u_max, decay, damping, windows
//
// The blocks (each in its own file under design/constraints/):
//
//   decay    8 rows for Re lambda_k + sigma <= 0 on all eight eigenvalues,
//            as the coefficients of one quadratic factor per pair;
//   damping  4 rows: beta_min - beta_k <= 0, the oscillatory modes;
//   windows  8 rows: omega_min,k - omega_k <= 0, omega_k - omega_max,k <= 0;
//   torque   local reduction (the local maxima of |u|), sampled, or one
//            aggregated Kreisselmeier-Steinhauser row.
//
// Rows whose identity can change are sorted by value, largest first, so a
// row does not jump when two eigenvalues or two peaks change places. Rows
// that keep their meaning matter to Ipopt (one slack per row) and to the
// quasi-Newton updates of SLSQP (design/gain-design.md).
//
// Every member is evaluated on its output-feedback loop with the structure
// (design/output_feedback.h, GainStructure::Loop: the 8-state loop for
// gains, with the filter states for a roll-off), so the blocks and the
// objective give their gradients in (p, s) for any structure and any loop
// size; a structure without states takes the fixed-size 8-state
// sensitivities, d lambda / dp = (d lambda / dg) C_y^T. u(t) is the linear
// closed-loop torque from the post-maneuver state (z0, 0); gradients are
// exact (closed_loop.h, closed_loop_response.h, torque_peaks.h).
// The solver sees scaled variables: p_i = c_i x_i with
// c_i = max(|p_start,i|, 1e-2 max_j |p_start,j|), fixed by the constructor
// (p_start: the start gains projected onto the structure,
// GainStructure::Parameters); s is in 1/s (decay) or in units of
// u_max (torque).

#include <string>
#include <vector>

#include "design/closed_loop.h"
#include "design/constraint_block.h"
#include "design/controller.h"
#include "design/formulation_options.h"
#include "design/objective.h"

namespace antenna {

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

class GainFormulation {
 public:
  /// Finds the objective and its blocks in the registry and fixes the
  /// variable scaling, the objective scaling (ScaleAt) and the
  /// sampled-torque margin from `start_gains` (report units). Throws
  /// std::invalid_argument for invalid options (an unknown objective).
  GainFormulation(const DesignPlant& plant, const FormulationOptions& options, const Vector8d& start_gains);
  /// The multi-model problem (the robust formulations of design/robust.md):
  /// the rows of every member one after the other, the objective shared:
  /// max_decay maximizes the worst member's weighted decay, min_peak_torque
  /// minimizes the worst weighted peak, min_norm keeps every member's
  /// decay, damping, windows and torque. `options.initial_deviation` is not
  /// used (each member has its own). At least one member; each weight in
  /// [0, 1e3], and for an epigraph objective at least one above 0.
  GainFormulation(std::vector<FormulationMember> members, const FormulationOptions& options,
                  const Vector8d& start_gains);
  /// The same on plants of any size (SystemMember: the FE mast on r modes):
  /// each member's loop is GainStructure::Loop of its system, from
  /// (x0, 0); the structure's gains are in the report's units of
  /// `normalization_kgm2` (m L^3), the start too. Throws
  /// std::invalid_argument for a system the structure cannot close
  /// (a measurement that is not an output) or an initial state of another
  /// size.
  GainFormulation(std::vector<SystemMember> members, double normalization_kgm2, const FormulationOptions& options,
                  const Vector8d& start_gains);

  /// The structure's parameter count n_p, then s: n_p or n_p + 1.
  int num_variables() const { return num_parameters() + (has_slack_ ? 1 : 0); }
  int num_parameters() const { return structure_.num_parameters(); }
  bool has_slack() const { return has_slack_; }
  const GainStructure& structure() const { return structure_; }
  /// Member k's closed loop with the structure (GainStructure::Loop).
  const MemberLoop& loop(int k) const { return loops_[static_cast<size_t>(k)]; }
  int num_constraints() const { return num_constraints_; }
  int num_members() const { return static_cast<int>(members_.size()); }
  /// Member k's rows are [k rows_per_member(), (k + 1) rows_per_member()).
  int rows_per_member() const { return rows_per_member_; }
  /// The scaled start: x for the start gains, s where the constraints are
  /// just met. The start gains are projected onto the structure first
  /// (StartGains()).
  const std::vector<double>& StartingPoint() const { return start_; }
  /// The start's gains: the given ones projected onto the structure.
  const Vector8d& StartGains() const { return start_gains_; }
  /// x with the epigraph variable s set where the rows are just met by the
  /// gains of x (the slowest weighted decay for max_decay, the largest
  /// weighted peak for min_peak_torque, as at the start); x itself for
  /// min_norm. Throws where the closed loop has no eigendecomposition.
  std::vector<double> WithTightSlack(const double* x) const;
  std::vector<double> LowerBounds() const;
  std::vector<double> UpperBounds() const;
  /// g = C_y^T p of x (report units).
  Vector8d Gains(const double* x) const;
  /// p of x (report units).
  Eigen::VectorXd Parameters(const double* x) const;

  /// f(x) (size n); grad if not null: the objective's Value, scaled by its
  /// ScaleAt the start.
  double Objective(const double* x, double* grad) const;
  /// c(x) <= 0 (size m); jac row-major m x n if not null. Where the closed
  /// loop cannot be evaluated, every row is +1 without gradient (the
  /// solvers then shorten the step; Ipopt is told the point is invalid).
  void Constraints(const double* x, double* c, double* jac, FormulationWorkspace* w) const;

  const FormulationOptions& options() const { return options_; }
  const DesignObjective& objective() const { return *objective_; }
  const std::vector<const ConstraintBlock*>& blocks() const { return blocks_; }

 private:
  /// The rest of construction, once members_, loops_ and structure_ are set.
  void Init(const Vector8d& start_gains);
  void Evaluate(const double* x, bool gradient, FormulationWorkspace* w) const;
  double TightSlack(const Eigen::VectorXd& parameters) const;
  /// out (n) = the (p, s) gradient `natural` (n_p + 1) scaled to x.
  void Chain(const double* natural, double* out) const;

  std::vector<FormulationMember> members_;
  std::vector<MemberLoop> loops_;  ///< one per member
  FormulationOptions options_;
  GainStructure structure_;
  const DesignObjective* objective_ = nullptr;
  std::vector<const ConstraintBlock*> blocks_;
  int epigraph_ = -1;  ///< the index in blocks_ of the objective's epigraph block, or -1
  int rows_per_member_ = 0;
  bool has_slack_ = false;
  int num_constraints_ = 0;
  double objective_scale_ = 1.0;
  Eigen::VectorXd variable_scale_;  ///< c (n_p): dp/dx
  Vector8d start_gains_ = Vector8d::Zero();
  /// Sampled torques are held to u_max cos(w_max h / 2) (h the sample step,
  /// w_max the fastest closed-loop frequency at the start): a sinusoid of
  /// frequency w_max sampled every h peaks at most 1/cos(w_max h / 2) above
  /// its largest sample, so the limit also holds between the samples.
  std::vector<double> torque_margin_;  ///< per member
  std::vector<double> start_;
};

}  // namespace antenna

#endif  // ANTENNA_DESIGN_FORMULATION_H_
