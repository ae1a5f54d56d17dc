#include "sim/simulation.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "dynamics/lagrange.h"
#include "dynamics/mass_matrix_series.h"

namespace antenna {
namespace {

Eigen::Vector4d Q(const State& x) { return {x[0], x[1], x[2], x[3]}; }
Eigen::Vector4d Qd(const State& x) { return {x[4], x[5], x[6], x[7]}; }

void Finish(SimulationResult* r, const MotorLaw& motor,
            const std::function<double(const State&)>& energy) {
  for (size_t i = 0; i < r->integration.t.size(); ++i) {
    bool clipped = false;
    const double* xk = r->controller_states.empty() ? nullptr : r->controller_states[i].data();
    r->torque_Nm.push_back(motor.Torque(r->integration.t[i], r->integration.x[i], &clipped, xk));
    r->saturated = r->saturated || clipped;
    r->energy_J.push_back(energy(r->integration.x[i]));
  }
}

}  // namespace

bool ControllerDynamics::IsValid(std::string* error) const {
  const int n = states();
  const bool sizes = n >= 1 && a.cols() == n && b.rows() == n && b.cols() == 8 && c.rows() == 1 && c.cols() == n &&
                     d.rows() == 1 && d.cols() == 8;
  if (!sizes) {
    if (error) *error = "controller: a is n x n (n >= 1), b n x 8, c 1 x n, d 1 x 8";
    return false;
  }
  if (!a.allFinite() || !b.allFinite() || !c.allFinite() || !d.allFinite()) {
    if (error) *error = "controller: every entry must be finite";
    return false;
  }
  return true;
}

double MotorLaw::Torque(double t, const State& x, bool* clipped, const double* controller_state) const {
  double u = profile.TorqueAt(t);
  if (feedback && t >= feedback_start_s) {
    Vector8d dz;
    for (int i = 0; i < 8; ++i) dz(i) = x[i];
    dz(2) -= reference_pitch_rad;
    if (controller) {
      u += (controller->d * dz)(0);
      if (controller_state) {
        u += (controller->c * Eigen::Map<const Eigen::VectorXd>(controller_state, controller->states()))(0);
      }
    } else {
      u -= gain_si.dot(dz);
    }
  }
  const double limited = std::clamp(u, -saturation_Nm, saturation_Nm);
  if (clipped) *clipped = limited != u;
  return limited;
}

Vector8d GainsToSi(const Vector8d& report_units, double normalization_kgm2) {
  return normalization_kgm2 * report_units;
}

bool SimulationSetup::IsValid(std::string* error) const {
  if (!(t_end_s > t0_s)) {
    if (error) *error = "the horizon must be positive (t_end > t0)";
    return false;
  }
  if (output_points < 2) {
    if (error) *error = "output_points must be at least 2";
    return false;
  }
  for (double v : x0) {
    if (!std::isfinite(v)) {
      if (error) *error = "the initial state must be finite";
      return false;
    }
  }
  return integrator.IsValid(error);
}

namespace {

// x' = (q', q''(x, t)) integrated through the motor's switch times, then the
// torque and energy at every output time.
// (A template: the accelerations are called once per right-hand side, and
// one indirect call less is measurable, design/performance.md.)
template <class Accelerations>
SimulationResult Run(const Accelerations& accelerations, const MotorLaw& motor,
                     const SimulationSetup& setup,
                     const std::function<double(const State&)>& energy) {
  const std::vector<double>& breaks = motor.profile.switch_times_s;
  SimulationResult r;
  if (!(motor.feedback && motor.controller)) {
    const OdeSystem system = [&](const State& x, State& dxdt, double t) {
      const Eigen::Vector4d qdd = accelerations(x, motor.Torque(t, x));
      for (int i = 0; i < 4; ++i) {
        dxdt[i] = x[4 + i];
        dxdt[4 + i] = qdd(i);
      }
    };
    r.integration = Integrate(system, setup.x0,
                              OutputTimes(setup.t0_s, setup.t_end_s, setup.output_points, breaks),
                              breaks, setup.integrator);
    Finish(&r, motor, energy);
    return r;
  }
  // A controller with states: the joint state (x, x_k), x_k(t0) = 0; the
  // controller's states rest until the feedback starts (a breakpoint).
  const ControllerDynamics& k = *motor.controller;
  const int nk = k.states();
  // The controller's states switch on with the feedback: that must be an
  // integration breakpoint (a switch time of the profile), or before t0.
  if (std::isfinite(motor.feedback_start_s) && motor.feedback_start_s > setup.t0_s &&
      std::find(breaks.begin(), breaks.end(), motor.feedback_start_s) == breaks.end()) {
    throw std::invalid_argument(
        "MotorLaw: a controller with states starts its feedback at a switch time of the profile or before t0");
  }
  const DynamicOdeSystem system = [&](const DynamicState& xj, DynamicState& dxdt, double t) {
    State x;
    std::copy(xj.begin(), xj.begin() + 8, x.begin());
    const Eigen::Vector4d qdd = accelerations(x, motor.Torque(t, x, nullptr, xj.data() + 8));
    for (int i = 0; i < 4; ++i) {
      dxdt[i] = x[4 + i];
      dxdt[4 + i] = qdd(i);
    }
    Eigen::Map<Eigen::VectorXd> dxk(dxdt.data() + 8, nk);
    if (t >= motor.feedback_start_s) {
      Vector8d dz;
      for (int i = 0; i < 8; ++i) dz(i) = x[i];
      dz(2) -= motor.reference_pitch_rad;
      dxk = k.a * Eigen::Map<const Eigen::VectorXd>(xj.data() + 8, nk) + k.b * dz;
    } else {
      dxk.setZero();
    }
  };
  DynamicState x0(8 + nk, 0.0);
  std::copy(setup.x0.begin(), setup.x0.end(), x0.begin());
  const DynamicIntegrationResult joint =
      Integrate(system, x0, OutputTimes(setup.t0_s, setup.t_end_s, setup.output_points, breaks), breaks,
                setup.integrator);
  r.integration.t = joint.t;
  r.integration.stats = joint.stats;
  r.integration.termination = joint.termination;
  r.integration.message = joint.message;
  for (const DynamicState& xj : joint.x) {
    State x;
    std::copy(xj.begin(), xj.begin() + 8, x.begin());
    r.integration.x.push_back(x);
    r.controller_states.push_back(Eigen::Map<const Eigen::VectorXd>(xj.data() + 8, nk));
  }
  Finish(&r, motor, energy);
  return r;
}

}  // namespace

SimulationResult SimulateNonlinear(const AntennaModel& model, const MotorLaw& motor,
                                   const SimulationSetup& setup) {
  std::string error;
  if (!setup.IsValid(&error)) throw std::invalid_argument(error);
  if (!motor.profile.IsValid(&error)) throw std::invalid_argument(error);
  // M(q) and h(q, q') from the trigonometric series of the model's own
  // M(q) (dynamics/mass_matrix_series.h): the Jet path's result to rounding,
  // at a fraction of its cost (design/performance.md).
  const MassMatrixSeries series(model);
  if (motor.controller && !motor.controller->IsValid(&error)) throw std::invalid_argument(error);
  return Run(
      [&](const State& x, double u) {
        return SeriesAccelerations(model, series, Q(x), Qd(x), u, setup.gimbal_rest_rad);
      },
      motor, setup,
      [&](const State& x) { return MechanicalEnergy(model, Q(x), Qd(x), setup.gimbal_rest_rad); });
}

SimulationResult SimulateLinear(const LinearizedSystem& sys, const MotorLaw& motor_in,
                                const SimulationSetup& setup) {
  std::string error;
  if (!setup.IsValid(&error)) throw std::invalid_argument(error);
  if (!motor_in.profile.IsValid(&error)) throw std::invalid_argument(error);
  MotorLaw motor = motor_in;
  motor.reference_pitch_rad = 0.0;  // states are deviations already
  const Eigen::LLT<Eigen::Matrix4d> llt(sys.mass);
  const Eigen::Matrix4d minv_k = llt.solve(sys.stiffness), minv_c = llt.solve(sys.damping);
  const Eigen::Vector4d minv_b = llt.solve(sys.input);
  if (motor.controller && !motor.controller->IsValid(&error)) throw std::invalid_argument(error);
  return Run(
      [&](const State& x, double u) -> Eigen::Vector4d {
        return -minv_k * Q(x) - minv_c * Qd(x) + minv_b * u;
      },
      motor, setup,
      [&](const State& x) {
        return 0.5 * Qd(x).dot(sys.mass * Qd(x)) + 0.5 * Q(x).dot(sys.stiffness * Q(x));
      });
}

}  // namespace antenna
