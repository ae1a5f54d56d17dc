#include "design/controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace antenna {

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

StaticGainStructure::StaticGainStructure(std::string name, Eigen::MatrixXd measurement,
                                         std::vector<std::string> measurement_names,
                                         std::vector<std::string> parameter_names, double normalization_kgm2)
    : name_(std::move(name)),
      measurement_(std::move(measurement)),
      measurement_names_(std::move(measurement_names)),
      parameter_names_(std::move(parameter_names)),
      normalization_kgm2_(normalization_kgm2) {
  const Eigen::Index n = measurement_.rows();
  if (measurement_.cols() != 8 || n < 1 || n > 8) {
    throw std::invalid_argument(name_ + ": the measurement matrix must have 8 columns and 1 to 8 rows");
  }
  if (static_cast<Eigen::Index>(measurement_names_.size()) != n ||
      static_cast<Eigen::Index>(parameter_names_.size()) != n) {
    throw std::invalid_argument(name_ + ": one measurement name and one parameter name per row");
  }
  for (size_t i = 0; i < measurement_names_.size(); ++i) {
    if (std::find(measurement_names_.begin(), measurement_names_.begin() + static_cast<std::ptrdiff_t>(i),
                  measurement_names_[i]) != measurement_names_.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw std::invalid_argument(name_ + ": " + measurement_names_[i] + " is measured twice");
    }
  }
  if (!measurement_.allFinite()) throw std::invalid_argument(name_ + ": every measurement entry must be finite");
  if (!(normalization_kgm2_ > 0.0) || !std::isfinite(normalization_kgm2_)) {
    throw std::invalid_argument(name_ + ": the normalization m L^3 must be finite and above 0");
  }
  if (Eigen::FullPivLU<Eigen::MatrixXd>(measurement_).rank() != n) {
    throw std::invalid_argument(name_ + ": the measurements are not independent (rank below their count)");
  }
  gain_map_ = measurement_.transpose();
}

StateSpaceSystem StaticGainStructure::Realize(const Eigen::VectorXd& p) const {
  if (p.size() != num_parameters()) {
    throw std::invalid_argument(name_ + ": " + std::to_string(num_parameters()) + " parameters, got " +
                                std::to_string(p.size()));
  }
  StateSpaceSystem k;
  const int n = num_parameters();
  k.a = Eigen::MatrixXd::Zero(0, 0);
  k.b = Eigen::MatrixXd::Zero(0, n);
  k.c = Eigen::MatrixXd::Zero(1, 0);
  k.d = -normalization_kgm2_ * p.transpose();  // u = -m L^3 p^T y
  k.inputs = measurement_names_;
  k.outputs = {kMotorTorqueName};
  return k;
}

StateSpaceSystem StaticGainStructure::Derivative(const Eigen::VectorXd& p, int i) const {
  if (i < 0 || i >= num_parameters()) throw std::invalid_argument(name_ + ": parameter index out of range");
  StateSpaceSystem k = Realize(Eigen::VectorXd::Zero(p.size()));
  k.d(0, i) = -normalization_kgm2_;
  return k;
}

Vector8d StaticGainStructure::Gains(const Eigen::VectorXd& p) const {
  if (p.size() != num_parameters()) {
    throw std::invalid_argument(name_ + ": " + std::to_string(num_parameters()) + " parameters, got " +
                                std::to_string(p.size()));
  }
  return gain_map_ * p;
}

Eigen::VectorXd StaticGainStructure::Parameters(const Vector8d& g) const {
  // min |C_y^T p - g|: C_y C_y^T p = C_y g (C_y of full row rank).
  return (measurement_ * gain_map_).ldlt().solve(measurement_ * g);
}

StaticGainStructure StateFeedbackStructure(double normalization_kgm2) {
  return StaticGainStructure("state_feedback", Eigen::MatrixXd::Identity(8, 8), DesignStateNames(),
                             {"g1", "g2", "g3", "g4", "g5", "g6", "g7", "g8"}, normalization_kgm2);
}

StateSpaceSystem DesignPlantSystem(const DesignPlant& plant) {
  const Eigen::PartialPivLU<Matrix8d> a(plant.A());
  StateSpaceSystem g;
  g.a = a.solve(plant.system.FirstOrderB());
  g.b = a.solve(plant.InputColumn());
  g.c = Eigen::MatrixXd::Identity(8, 8);
  g.d = Eigen::MatrixXd::Zero(8, 1);
  g.states = DesignStateNames();
  g.inputs = {kMotorTorqueName};
  g.outputs = DesignStateNames();
  return g;
}

Eigen::MatrixXd ClosedLoopStateMatrix(const DesignPlant& plant, const StateSpaceSystem& controller) {
  std::string error;
  if (!controller.IsValid(&error)) throw std::invalid_argument("controller: " + error);
  if (controller.outputs != std::vector<std::string>{kMotorTorqueName}) {
    throw std::invalid_argument("controller: must give the motor torque, one output");
  }
  // y = S z: each input one of the design states, each state at most once.
  const std::vector<std::string>& names = DesignStateNames();
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(controller.num_inputs(), 8);
  for (int i = 0; i < controller.num_inputs(); ++i) {
    const auto it = std::find(names.begin(), names.end(), controller.inputs[static_cast<size_t>(i)]);
    if (it == names.end()) {
      throw std::invalid_argument("controller: input " + controller.inputs[static_cast<size_t>(i)] +
                                  " is not one of the 8 design states");
    }
    const int j = static_cast<int>(it - names.begin());
    if (s.col(j).any()) throw std::invalid_argument("controller: " + *it + " is an input twice");
    s(i, j) = 1.0;
  }
  const int nk = controller.num_states();
  const Eigen::PartialPivLU<Eigen::MatrixXd> a(Eigen::MatrixXd(plant.A()));
  const Eigen::VectorXd input = plant.InputColumn();
  const Eigen::MatrixXd b0 = plant.system.FirstOrderB();
  Eigen::MatrixXd cl(8 + nk, 8 + nk);
  cl.topLeftCorner(8, 8) = a.solve(b0 + input * (controller.d * s));
  if (nk == 0) return cl;  // a static controller (Eigen's LU solve of an 8 x 0 block is undefined behaviour)
  cl.topRightCorner(8, nk) = a.solve(input * controller.c);
  cl.bottomLeftCorner(nk, 8) = controller.b * s;
  cl.bottomRightCorner(nk, nk) = controller.a;
  return cl;
}

}  // namespace antenna
