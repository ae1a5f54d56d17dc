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

namespace {

// y = S z for controller inputs named from the design states, each once.
Eigen::MatrixXd DesignStateSelection(const std::vector<std::string>& inputs) {
  const std::vector<std::string>& names = DesignStateNames();
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(inputs.size()), 8);
  for (size_t i = 0; i < inputs.size(); ++i) {
    const auto it = std::find(names.begin(), names.end(), inputs[i]);
    if (it == names.end()) {
      throw std::invalid_argument("controller: input " + inputs[i] + " is not one of the 8 design states");
    }
    const auto j = it - names.begin();
    if (s.col(j).any()) throw std::invalid_argument("controller: " + *it + " is an input twice");
    s(static_cast<Eigen::Index>(i), j) = 1.0;
  }
  return s;
}

// Whether C_y is the rows of I of the design states its measurements are
// named after (the form whose measurements are signals by name).
bool SelectsNamedStates(const Eigen::MatrixXd& c, const std::vector<std::string>& measurements) {
  const std::vector<std::string>& names = DesignStateNames();
  for (const std::string& m : measurements) {
    if (std::find(names.begin(), names.end(), m) == names.end()) return false;
  }
  return c == DesignStateSelection(measurements);
}

}  // namespace

GainStructure::GainStructure(std::string name, Eigen::MatrixXd measurement, std::vector<std::string> measurement_names,
                             std::vector<std::string> parameter_names, double normalization_kgm2, double filter_rad_s)
    : name_(std::move(name)),
      measurement_(std::move(measurement)),
      measurement_names_(std::move(measurement_names)),
      parameter_names_(std::move(parameter_names)),
      normalization_kgm2_(normalization_kgm2),
      filter_rad_s_(filter_rad_s) {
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
  if (filter_rad_s_ != 0.0) {
    if (!(filter_rad_s_ > 0.0 && filter_rad_s_ <= 1e4)) {
      throw std::invalid_argument(name_ + ": the roll-off corner must be 0 (none) or in (0, 1e4] rad/s");
    }
    // The filter's inputs are signals by name: C_y must select design states.
    if (!SelectsNamedStates(measurement_, measurement_names_)) {
      throw std::invalid_argument(name_ + ": a roll-off needs each measurement to be a design state by name");
    }
  }
}

LinearParametrization GainStructure::Parametrization() const {
  // Signals by name: C_y must be rows of I of the named design states (the
  // filter's constructor checks it; without one, here).
  if (!SelectsNamedStates(measurement_, measurement_names_)) {
    throw std::invalid_argument(name_ + ": a loop of a system needs each measurement to be a design state by name");
  }
  if (filter_rad_s_ > 0.0) {
    return FilteredMeasurementParametrization(measurement_names_, filter_rad_s_, normalization_kgm2_);
  }
  const Eigen::Index n = measurement_.rows();
  LinearParametrization k;
  k.a_k = Eigen::MatrixXd::Zero(0, 0);
  k.b_k = Eigen::MatrixXd::Zero(0, n);
  k.p_y = Eigen::MatrixXd::Identity(n, n);
  k.p_k = Eigen::MatrixXd::Zero(n, 0);
  k.scale = normalization_kgm2_;
  k.inputs = measurement_names_;
  return k;
}

OutputFeedbackLoop GainStructure::Loop(const StateSpaceSystem& plant) const {
  return ClosedLoopOf(plant, Parametrization());
}

OutputFeedbackLoop GainStructure::Loop(const DesignPlant& plant) const {
  if (filter_rad_s_ > 0.0) {
    return ClosedLoopOf(plant, FilteredMeasurementParametrization(measurement_names_, filter_rad_s_,
                                                                  normalization_kgm2_));
  }
  OutputFeedbackLoop loop = plant.StateFeedbackLoop();
  loop.m = measurement_;
  loop.scale = normalization_kgm2_;
  return loop;
}

StateSpaceSystem GainStructure::Realize(const Eigen::VectorXd& p) const {
  if (p.size() != num_parameters()) {
    throw std::invalid_argument(name_ + ": " + std::to_string(num_parameters()) + " parameters, got " +
                                std::to_string(p.size()));
  }
  if (filter_rad_s_ > 0.0) {
    return FilteredMeasurementParametrization(measurement_names_, filter_rad_s_, normalization_kgm2_).Realize(p);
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

StateSpaceSystem GainStructure::Derivative(const Eigen::VectorXd& p, int i) const {
  if (i < 0 || i >= num_parameters()) throw std::invalid_argument(name_ + ": parameter index out of range");
  StateSpaceSystem k = Realize(Eigen::VectorXd::Zero(p.size()));
  k.a.setZero();  // the filter's dynamics do not depend on p
  k.b.setZero();
  if (filter_rad_s_ > 0.0) {
    k.c(0, i) = -normalization_kgm2_;  // u = -m L^3 p^T x_k
  } else {
    k.d(0, i) = -normalization_kgm2_;
  }
  return k;
}

Vector8d GainStructure::Gains(const Eigen::VectorXd& p) const {
  if (p.size() != num_parameters()) {
    throw std::invalid_argument(name_ + ": " + std::to_string(num_parameters()) + " parameters, got " +
                                std::to_string(p.size()));
  }
  return gain_map_ * p;
}

Eigen::VectorXd GainStructure::Parameters(const Vector8d& g) const {
  // min |C_y^T p - g|: C_y C_y^T p = C_y g (C_y of full row rank).
  return (measurement_ * gain_map_).ldlt().solve(measurement_ * g);
}

GainStructure StateFeedbackStructure(double normalization_kgm2, double filter_rad_s) {
  return GainStructure("state_feedback", Eigen::MatrixXd::Identity(8, 8), DesignStateNames(),
                       {"g1", "g2", "g3", "g4", "g5", "g6", "g7", "g8"}, normalization_kgm2, filter_rad_s);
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

bool LinearParametrization::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  const Eigen::Index nk = a_k.rows(), ny = b_k.cols(), np = p_y.rows();
  if (a_k.cols() != nk || b_k.rows() != nk || p_y.cols() != ny || p_k.rows() != np || p_k.cols() != nk) {
    return fail("controller: A_k n_k x n_k, B_k n_k x n_y, P_y n_p x n_y, P_k n_p x n_k");
  }
  if (np < 1 || np > kMaxLoopParameters) return fail("controller: 1 to 32 parameters");
  if (static_cast<Eigen::Index>(inputs.size()) != ny || static_cast<Eigen::Index>(states.size()) != nk) {
    return fail("controller: one name per input and per state");
  }
  for (size_t i = 0; i < inputs.size(); ++i) {
    if (std::find(inputs.begin(), inputs.begin() + static_cast<std::ptrdiff_t>(i), inputs[i]) !=
        inputs.begin() + static_cast<std::ptrdiff_t>(i)) {
      return fail("controller: input " + inputs[i] + " is listed twice");
    }
  }
  if (!a_k.allFinite() || !b_k.allFinite() || !p_y.allFinite() || !p_k.allFinite()) {
    return fail("controller: every entry must be finite");
  }
  if (!(scale > 0.0) || !std::isfinite(scale)) return fail("controller: the normalisation s must be finite and above 0");
  return true;
}

StateSpaceSystem LinearParametrization::Realize(const Eigen::VectorXd& p) const {
  std::string error;
  if (!IsValid(&error)) throw std::invalid_argument(error);
  if (p.size() != num_parameters()) {
    throw std::invalid_argument("controller: " + std::to_string(num_parameters()) + " parameters, got " +
                                std::to_string(p.size()));
  }
  StateSpaceSystem k;
  k.a = a_k;
  k.b = b_k;
  k.c = -scale * (p.transpose() * p_k);
  k.d = -scale * (p.transpose() * p_y);
  k.states = states;
  k.inputs = inputs;
  k.outputs = {kMotorTorqueName};
  return k;
}

LinearParametrization FilteredMeasurementParametrization(const std::vector<std::string>& measured_states,
                                                         double corner_rad_s, double normalization_kgm2) {
  if (!(corner_rad_s > 0.0 && corner_rad_s <= 1e4)) {
    throw std::invalid_argument("filter corner: must be in (0, 1e4] rad/s");
  }
  const std::vector<std::string>& names = DesignStateNames();
  const auto n = static_cast<Eigen::Index>(measured_states.size());
  if (n < 1 || n > 8) throw std::invalid_argument("filtered measurements: 1 to 8 of the design states");
  LinearParametrization k;
  for (const std::string& s : measured_states) {
    if (std::find(names.begin(), names.end(), s) == names.end()) {
      throw std::invalid_argument("filtered measurements: '" + s + "' is not a design state");
    }
    k.states.push_back(s + "_filtered");
  }
  k.inputs = measured_states;
  k.a_k = -corner_rad_s * Eigen::MatrixXd::Identity(n, n);
  k.b_k = corner_rad_s * Eigen::MatrixXd::Identity(n, n);
  k.p_y = Eigen::MatrixXd::Zero(n, n);
  k.p_k = Eigen::MatrixXd::Identity(n, n);
  k.scale = normalization_kgm2;
  std::string error;
  if (!k.IsValid(&error)) throw std::invalid_argument("filtered measurements: " + error);
  return k;
}


OutputFeedbackLoop ClosedLoopOf(const DesignPlant& plant, const LinearParametrization& k) {
  std::string error;
  if (!k.IsValid(&error)) throw std::invalid_argument(error);
  const Eigen::MatrixXd s = DesignStateSelection(k.inputs);
  const Eigen::Index nk = k.a_k.rows(), n = 8 + nk;
  OutputFeedbackLoop loop;
  loop.e = Eigen::MatrixXd::Identity(n, n);
  loop.e.topLeftCorner(8, 8) = plant.A();
  loop.a0 = Eigen::MatrixXd::Zero(n, n);
  loop.a0.topLeftCorner(8, 8) = plant.system.FirstOrderB();
  loop.b = Eigen::VectorXd::Zero(n);
  loop.b.head(8) = plant.InputColumn();
  loop.m.resize(k.num_parameters(), n);
  loop.m.leftCols(8) = k.p_y * s;
  if (nk > 0) {  // no block at an offset of an empty matrix (UndefinedBehaviorSanitizer)
    loop.a0.bottomLeftCorner(nk, 8) = k.b_k * s;
    loop.a0.bottomRightCorner(nk, nk) = k.a_k;
    loop.m.rightCols(nk) = k.p_k;
  }
  loop.scale = k.scale;
  loop.states = DesignStateNames();
  loop.states.insert(loop.states.end(), k.states.begin(), k.states.end());
  return loop;
}

OutputFeedbackLoop ClosedLoopOf(const StateSpaceSystem& plant, const LinearParametrization& k) {
  std::string error;
  if (!plant.IsValid(&error)) throw std::invalid_argument("plant: " + error);
  if (!k.IsValid(&error)) throw std::invalid_argument(error);
  const int e = plant.InputIndex(kMotorTorqueName);
  if (e < 0) throw std::invalid_argument(std::string("plant: no input ") + kMotorTorqueName);
  const Eigen::Index ny = static_cast<Eigen::Index>(k.inputs.size());
  Eigen::MatrixXd sc(ny, plant.num_states());  // S C: the measured rows
  for (Eigen::Index i = 0; i < ny; ++i) {
    const int o = plant.OutputIndex(k.inputs[static_cast<size_t>(i)]);
    if (o < 0) throw std::invalid_argument("controller: input " + k.inputs[static_cast<size_t>(i)] + " is not a plant output");
    if (plant.d(o, e) != 0.0) {
      throw std::invalid_argument("controller: " + k.inputs[static_cast<size_t>(i)] +
                                  " has a direct term in the motor torque (an output-feedback loop needs D = 0 there)");
    }
    sc.row(i) = plant.c.row(o);
  }
  const Eigen::Index np = plant.num_states(), nk = k.a_k.rows(), n = np + nk;
  OutputFeedbackLoop loop;
  loop.e = Eigen::MatrixXd::Identity(n, n);
  loop.a0 = Eigen::MatrixXd::Zero(n, n);
  loop.a0.topLeftCorner(np, np) = plant.a;
  loop.b = Eigen::VectorXd::Zero(n);
  loop.b.head(np) = plant.b.col(e);
  loop.m.resize(k.num_parameters(), n);
  loop.m.leftCols(np) = k.p_y * sc;
  if (nk > 0) {  // no block at an offset of an empty matrix (UndefinedBehaviorSanitizer)
    loop.a0.bottomLeftCorner(nk, np) = k.b_k * sc;
    loop.a0.bottomRightCorner(nk, nk) = k.a_k;
    loop.m.rightCols(nk) = k.p_k;
  }
  loop.scale = k.scale;
  loop.states = plant.states;
  loop.states.insert(loop.states.end(), k.states.begin(), k.states.end());
  return loop;
}

Eigen::MatrixXd ClosedLoopStateMatrix(const DesignPlant& plant, const StateSpaceSystem& controller) {
  std::string error;
  if (!controller.IsValid(&error)) throw std::invalid_argument("controller: " + error);
  if (controller.outputs != std::vector<std::string>{kMotorTorqueName}) {
    throw std::invalid_argument("controller: must give the motor torque, one output");
  }
  // y = S z: each input one of the design states, each state at most once.
  const Eigen::MatrixXd s = DesignStateSelection(controller.inputs);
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

namespace antenna {

ControllerDynamics MotorControllerOf(const StateSpaceSystem& controller) {
  if (controller.num_states() < 1) {
    throw std::invalid_argument("MotorControllerOf: a controller without states is the motor's state feedback");
  }
  if (controller.num_outputs() != 1) throw std::invalid_argument("MotorControllerOf: one output, the torque");
  const Eigen::MatrixXd s = DesignStateSelection(controller.inputs);
  return {controller.a, controller.b * s, controller.c, controller.d * s};
}

}  // namespace antenna
