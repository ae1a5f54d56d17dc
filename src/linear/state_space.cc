#include "linear/state_space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace antenna {

namespace {

int IndexOf(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

bool Distinct(const std::vector<std::string>& names, std::string* repeated) {
  for (size_t i = 0; i < names.size(); ++i) {
    if (IndexOf(names, names[i]) != static_cast<int>(i)) {
      *repeated = names[i];
      return false;
    }
  }
  return true;
}

// How the controller connects to the plant: y_k = S y, the driven plant
// input e, the plant's other inputs w.
struct Connection {
  Eigen::MatrixXd select;  // S, n_y x p
  int driven = -1;         // e
  std::vector<int> others; // w
};

Connection Connect(const StateSpaceSystem& plant, const StateSpaceSystem& controller) {
  std::string error;
  if (!plant.IsValid(&error)) throw std::invalid_argument("plant: " + error);
  if (!controller.IsValid(&error)) throw std::invalid_argument("controller: " + error);
  if (controller.num_outputs() != 1) {
    throw std::invalid_argument("controller: must have one output (a plant input), has " +
                                std::to_string(controller.num_outputs()));
  }
  Connection k;
  k.driven = plant.InputIndex(controller.outputs[0]);
  if (k.driven < 0) {
    throw std::invalid_argument("controller: its output " + controller.outputs[0] + " is not a plant input");
  }
  for (int j = 0; j < plant.num_inputs(); ++j) {
    if (j != k.driven) k.others.push_back(j);
  }
  k.select = Eigen::MatrixXd::Zero(controller.num_inputs(), plant.num_outputs());
  for (int i = 0; i < controller.num_inputs(); ++i) {
    const int j = plant.OutputIndex(controller.inputs[static_cast<size_t>(i)]);
    if (j < 0) {
      throw std::invalid_argument("controller: its input " + controller.inputs[static_cast<size_t>(i)] +
                                  " is not a plant output");
    }
    k.select(i, j) = 1.0;
  }
  return k;
}

Eigen::MatrixXd Columns(const Eigen::MatrixXd& m, const std::vector<int>& cols) {
  Eigen::MatrixXd out(m.rows(), static_cast<Eigen::Index>(cols.size()));
  for (size_t j = 0; j < cols.size(); ++j) out.col(static_cast<Eigen::Index>(j)) = m.col(cols[j]);
  return out;
}

}  // namespace

bool StateSpaceSystem::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  const Eigen::Index n = a.rows(), m = b.cols(), p = c.rows();
  if (a.cols() != n || b.rows() != n || c.cols() != n || d.rows() != p || d.cols() != m) {
    return fail("A, B, C, D sizes do not match (A n x n, B n x m, C p x n, D p x m)");
  }
  if (static_cast<Eigen::Index>(states.size()) != n || static_cast<Eigen::Index>(inputs.size()) != m ||
      static_cast<Eigen::Index>(outputs.size()) != p) {
    return fail("one name per state, input and output");
  }
  std::string repeated;
  if (!Distinct(inputs, &repeated)) return fail("input " + repeated + " is named twice");
  if (!Distinct(outputs, &repeated)) return fail("output " + repeated + " is named twice");
  if (!a.allFinite() || !b.allFinite() || !c.allFinite() || !d.allFinite()) {
    return fail("every entry must be finite");
  }
  return true;
}

int StateSpaceSystem::InputIndex(const std::string& name) const { return IndexOf(inputs, name); }
int StateSpaceSystem::OutputIndex(const std::string& name) const { return IndexOf(outputs, name); }

StateSpaceSystem Feedback(const StateSpaceSystem& plant, const StateSpaceSystem& controller) {
  const Connection k = Connect(plant, controller);
  const int np = plant.num_states(), nk = controller.num_states();
  const Eigen::VectorXd b_e = plant.b.col(k.driven), d_e = plant.d.col(k.driven);
  const Eigen::MatrixXd b_w = Columns(plant.b, k.others), d_w = Columns(plant.d, k.others);
  // u_e = C_k x_k + D_k S (C x + D_e u_e + D_w w), solved for u_e.
  const Eigen::MatrixXd ks = controller.d * k.select;  // 1 x p
  const double loop = 1.0 - (ks * d_e)(0);
  if (!(std::abs(loop) > 1e-12)) {
    throw std::invalid_argument("controller: an algebraic loop without a solution (1 - D_k D_p = 0)");
  }
  const Eigen::RowVectorXd u_x = ks * plant.c / loop;
  const Eigen::RowVectorXd u_k = controller.c / loop;
  const Eigen::RowVectorXd u_w = ks * d_w / loop;
  const Eigen::MatrixXd bks = controller.b * k.select;  // n_k x p

  StateSpaceSystem cl;
  cl.a.resize(np + nk, np + nk);
  cl.a.topLeftCorner(np, np) = plant.a + b_e * u_x;
  cl.a.topRightCorner(np, nk) = b_e * u_k;
  cl.a.bottomLeftCorner(nk, np) = bks * (plant.c + d_e * u_x);
  cl.a.bottomRightCorner(nk, nk) = controller.a + bks * d_e * u_k;
  const Eigen::MatrixXd d_cl = d_w + d_e * u_w;
  cl.b.resize(np + nk, static_cast<Eigen::Index>(k.others.size()));
  if (cl.b.cols() > 0) {  // a block at an offset of an empty matrix is undefined behaviour (UBSan)
    cl.b.topRows(np) = b_w + b_e * u_w;
    cl.b.bottomRows(nk) = bks * d_cl;
  }
  cl.c.resize(plant.num_outputs(), np + nk);
  cl.c.leftCols(np) = plant.c + d_e * u_x;
  cl.c.rightCols(nk) = d_e * u_k;
  cl.d = d_cl;
  cl.states = plant.states;
  cl.states.insert(cl.states.end(), controller.states.begin(), controller.states.end());
  for (int j : k.others) cl.inputs.push_back(plant.inputs[static_cast<size_t>(j)]);
  cl.outputs = plant.outputs;
  return cl;
}

StateSpaceSystem LoopAtInput(const StateSpaceSystem& plant, const StateSpaceSystem& controller) {
  const Connection k = Connect(plant, controller);
  const int np = plant.num_states(), nk = controller.num_states();
  const Eigen::VectorXd b_e = plant.b.col(k.driven), d_e = plant.d.col(k.driven);
  const Eigen::MatrixXd ks = controller.d * k.select;
  const Eigen::MatrixXd bks = controller.b * k.select;
  StateSpaceSystem l;
  l.a = Eigen::MatrixXd::Zero(np + nk, np + nk);
  l.a.topLeftCorner(np, np) = plant.a;
  l.a.bottomLeftCorner(nk, np) = bks * plant.c;
  l.a.bottomRightCorner(nk, nk) = controller.a;
  l.b.resize(np + nk, 1);
  l.b.topRows(np) = b_e;
  l.b.bottomRows(nk) = bks * d_e;
  l.c.resize(1, np + nk);
  l.c.leftCols(np) = -ks * plant.c;
  l.c.rightCols(nk) = -controller.c;
  l.d = -ks * d_e;
  l.states = plant.states;
  l.states.insert(l.states.end(), controller.states.begin(), controller.states.end());
  l.inputs = {plant.inputs[static_cast<size_t>(k.driven)]};
  l.outputs = {"loop_" + controller.outputs[0]};
  return l;
}

}  // namespace antenna
