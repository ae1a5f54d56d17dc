#ifndef ANTENNA_DESIGN_CONSTRAINT_BLOCK_H_
#define ANTENNA_DESIGN_CONSTRAINT_BLOCK_H_

// One block of constraint rows c <= 0 of a gain formulation
// (design/formulation.h): a unit that declares its problem-file keys and its
// row count, evaluates its rows and their Jacobian on one member, and, for
// the re-check, its violation from the member's measures. A block is
// stateless; the registry (design/formulation_registry.h) holds one of each
// by name, and an objective (design/objective.h) lists the blocks of its
// formulation. Adding a block: its own file under design/constraints/ and
// one registry line (design/architecture.md).
//
// Rows whose identity can change (two eigenvalues or two peaks changing
// places) are written sorted by value, largest first (WriteSortedRows): the
// k-th largest of continuous functions is continuous, so a row does not jump.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "design/closed_loop.h"
#include "design/formulation_options.h"
#include "design/member_measures.h"

namespace antenna {

/// The columns of a block's Jacobian: the structure's parameters p (for
/// the state feedback the 8 gains g, report units), then the epigraph
/// variable s (BlockInput::slack_column(); 0 where the block is not the
/// epigraph). The formulation scales them to its own variables
/// (design/formulation.h), so that a block knows nothing of the scaling; the
/// loop (design/output_feedback.h) gives it the closed loop of any
/// structure and any plant size.
inline constexpr int kMaxBlockColumns = kMaxLoopParameters + 1;
using BlockGradient = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxBlockColumns>;

/// What a block sees of one member at one point (p, s).
struct BlockInput {
  const FormulationOptions& options;
  const FormulationMember& member;
  const MemberLoop& loop;                ///< the member's loop with the structure
  const LoopEigen& eigen;                ///< eigenvalues of the loop and d lambda / d p at p
  const std::vector<int>& oscillatory;   ///< OscillatoryByFrequency(eigen.analysis)
  const Eigen::VectorXd& parameters;     ///< p
  /// s when this block is the objective's epigraph on this member (a member
  /// with a weight above 0): its bound is then a function of s. Else null.
  const double* slack;
  /// The sampled torque form's factor on u_max (design/formulation.h).
  double torque_margin;
  bool gradient;                         ///< fill the Jacobian
  /// n_p + 1: the Jacobian's row length.
  int columns() const { return static_cast<int>(parameters.size()) + 1; }
  int slack_column() const { return static_cast<int>(parameters.size()); }
};

/// A row and its gradient with respect to (p, s) (fixed capacity: no heap).
struct BlockRow {
  double value = 0.0;
  BlockGradient gradient;
};
inline BlockRow MakeBlockRow(double value, int columns) { return {value, BlockGradient::Zero(columns)}; }
/// Writes `rows` sorted by value, largest first (a stable sort), into c and
/// jac (row-major, `columns` columns) from row 0; returns the count written.
int WriteSortedRows(std::vector<BlockRow> rows, double* c, double* jac, int columns);

class ConstraintBlock {
 public:
  virtual ~ConstraintBlock() = default;
  /// Its registry name.
  virtual const char* name() const = 0;
  /// The problem-file keys (in `design:`) the block reads.
  virtual std::vector<std::string> keys() const = 0;
  /// Those of keys() that set the bound which the epigraph variable replaces
  /// when the block is its objective's epigraph: not read then.
  virtual std::vector<std::string> bound_keys() const { return {}; }
  /// Whether a constraint member (weight 0) carries the block; if not, its
  /// rows there are -1 (inactive).
  virtual bool on_constraint_members() const { return true; }
  /// Whether the block's bound can be the epigraph variable s.
  virtual bool can_be_epigraph() const { return false; }
  /// Its row count per member for a loop of `loop_states` states (fixed for
  /// given options and structure: unused rows are -1).
  virtual int Rows(const FormulationOptions& options, int loop_states) const = 0;
  /// Its Rows() rows at one member into c and, if in.gradient, their
  /// gradients in (p, s) into jac (row-major Rows x in.columns(), zeroed by
  /// the caller). False where the rows cannot be evaluated (a non-finite value):
  /// the formulation then marks the point as failed.
  virtual bool Evaluate(const BlockInput& in, double* c, double* jac) const = 0;
  /// The re-check: the violation in the block's natural unit (Nm, 1/s,
  /// rad/s, damping ratio) at one member from its fine-grid measures; 0 or
  /// less when the block holds. Not asked of the epigraph block of a member
  /// in the objective.
  virtual double Violation(const MemberMeasures& m, const FormulationOptions& options,
                           const FormulationMember& member) const = 0;
  /// The robust check (design/robust.md): the shortfall of a member in the
  /// objective relative to the block's bound (dimensionless, > 0: short).
  virtual double RelativeShortfall(const MemberMeasures& m, const FormulationOptions& options) const = 0;
};

}  // namespace antenna

#endif  // ANTENNA_DESIGN_CONSTRAINT_BLOCK_H_
