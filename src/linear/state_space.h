#ifndef ANTENNA_LINEAR_STATE_SPACE_H_
#define ANTENNA_LINEAR_STATE_SPACE_H_

// Linear systems of any size with named signals, in MATLAB's and
// python-control's ss convention:
//
//   x' = A x + B u,   y = C x + D u
//
// A plant (the 4-DOF model at a pitch angle: design/controller.h
// DesignPlantSystem; the FE mast on r modes: fe/fe_analysis.h
// FeModalSystem) and a controller K(s; p) (design/controller.h) are both a
// StateSpaceSystem; they are connected by the names of their signals, never
// by position: a controller's inputs are some of the plant's outputs, its
// output one of the plant's inputs.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace antenna {

/// x' = A x + B u, y = C x + D u with named states, inputs and outputs.
struct StateSpaceSystem {
  Eigen::MatrixXd a, b, c, d;
  std::vector<std::string> states, inputs, outputs;
  int num_states() const { return static_cast<int>(a.rows()); }
  int num_inputs() const { return static_cast<int>(b.cols()); }
  int num_outputs() const { return static_cast<int>(c.rows()); }
  /// Sizes consistent (A n x n, B n x m, C p x n, D p x m, one name each),
  /// the input names distinct and the output names distinct, every entry
  /// finite.
  bool IsValid(std::string* error) const;
  /// The index of input (output) `name`, or -1.
  int InputIndex(const std::string& name) const;
  int OutputIndex(const std::string& name) const;
};

/// The closed loop of `plant` with `controller` in the loop u = y_k:
/// every controller input is a plant output (y_k's source, by name) and the
/// controller's one output is a plant input (by name). The state is
/// (x_p, x_k); the feedthrough loop (I - D_k S D_p e) u = ... is solved
/// (S picks the measured outputs, e the driven input), so outputs with a
/// direct term in u (accelerometers) are allowed. The result keeps the
/// plant's inputs other than the driven one and all of its outputs.
/// Throws std::invalid_argument for signals that do not connect, or for an
/// algebraic loop with 1 - D_k S D_p e = 0 (to 1e-12).
StateSpaceSystem Feedback(const StateSpaceSystem& plant, const StateSpaceSystem& controller);

/// The loop broken at the plant input the controller drives, in the
/// negative-feedback convention of margin/allmargin and python-control's
/// stability_margins (closed loop: 1 + L(s) = 0): L(s) = -K(s) S G_e(s),
/// one input and one output, the state (x_p, x_k). For the state feedback
/// u = -k^T z on z' = F z + d u it is k^T (sI - F)^-1 d.
/// Throws std::invalid_argument as Feedback does.
StateSpaceSystem LoopAtInput(const StateSpaceSystem& plant, const StateSpaceSystem& controller);

}  // namespace antenna

#endif  // ANTENNA_LINEAR_STATE_SPACE_H_
