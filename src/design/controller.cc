#include "design/controller.h"

#include <stdexcept>

#include <Eigen/LU>

namespace antenna {

bool StateSpaceSystem::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  const Eigen::Index n = a.rows(), m = b.cols(), p = c.rows();
  if (a.cols() != n || b.rows() != n || c.cols() != n || d.rows() != p || d.cols() != m) {
    return fail("controller: A, B, C, D sizes do not match (A n x n, B n x m, C p x n, D p x m)");
  }
  if (static_cast<Eigen::Index>(states.size()) != n || static_cast<Eigen::Index>(inputs.size()) != m ||
      static_cast<Eigen::Index>(outputs.size()) != p) {
    return fail("controller: one name per state, input and output");
  }
  if (!a.allFinite() || !b.allFinite() || !c.allFinite() || !d.allFinite()) {
    return fail("controller: every entry must be finite");
  }
  return true;
}

const std::vector<std::string>& DesignStateNames() {
  static const std::vector<std::string> names = {"th1_rad",        "th2_rad",        "th3_minus_alpha_rad",
                                                 "th4_rad",        "th1_rate_rad_s", "th2_rate_rad_s",
                                                 "th3_rate_rad_s", "th4_rate_rad_s"};
  return names;
}

StateSpaceSystem StateFeedbackController(const Vector8d& gains_si) {
  StateSpaceSystem k;
  k.a = Eigen::MatrixXd::Zero(0, 0);
  k.b = Eigen::MatrixXd::Zero(0, 8);
  k.c = Eigen::MatrixXd::Zero(1, 0);
  k.d = -gains_si.transpose();
  k.inputs = DesignStateNames();
  k.outputs = {kMotorTorqueName};
  return k;
}

std::vector<std::string> StateFeedbackStructure::parameter_names() const {
  return {"g1", "g2", "g3", "g4", "g5", "g6", "g7", "g8"};
}

StateSpaceSystem StateFeedbackStructure::Realize(const Eigen::VectorXd& p) const {
  if (p.size() != 8) throw std::invalid_argument("state_feedback: 8 parameters (the gains), got " + std::to_string(p.size()));
  return StateFeedbackController(normalization_kgm2_ * Vector8d(p));
}

StateSpaceSystem StateFeedbackStructure::Derivative(const Eigen::VectorXd& p, int i) const {
  if (p.size() != 8 || i < 0 || i >= 8) throw std::invalid_argument("state_feedback: parameter index out of range");
  StateSpaceSystem k = StateFeedbackController(Vector8d::Zero());
  k.d(0, i) = -normalization_kgm2_;  // D_k = -m L^3 g^T
  return k;
}

Eigen::MatrixXd ClosedLoopStateMatrix(const DesignPlant& plant, const StateSpaceSystem& controller) {
  std::string error;
  if (!controller.IsValid(&error)) throw std::invalid_argument(error);
  if (controller.inputs != DesignStateNames() || controller.outputs != std::vector<std::string>{kMotorTorqueName}) {
    throw std::invalid_argument("controller: must measure the 8 design states and give the motor torque");
  }
  const int nk = controller.num_states();
  const Eigen::PartialPivLU<Eigen::MatrixXd> a(Eigen::MatrixXd(plant.A()));
  const Eigen::VectorXd input = plant.InputColumn();
  const Eigen::MatrixXd b0 = plant.system.FirstOrderB();
  Eigen::MatrixXd cl(8 + nk, 8 + nk);
  cl.topLeftCorner(8, 8) = a.solve(b0 + input * controller.d);
  if (nk == 0) return cl;  // a static controller (Eigen's LU solve of an 8 x 0 block is undefined behaviour)
  cl.topRightCorner(8, nk) = a.solve(input * controller.c);
  cl.bottomLeftCorner(nk, 8) = controller.b;
  cl.bottomRightCorner(nk, nk) = controller.a;
  return cl;
}

}  // namespace antenna
