#include "fe/fe_maneuver.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <ceres/jet.h>
#include <Eigen/LU>

#include "dynamics/lagrange.h"
#include "analysis/settling.h"
#include "model/antenna_model.h"

namespace antenna {
namespace {



// The maneuver model of fe_maneuver.h.
class ManeuverModel {
 public:
  ManeuverModel(const SystemParameters& p, const BeamMesh& mesh, int beam_modes, double damping_ratio) : p_(p) {
    const CantileverBeam beam{mesh.length_m, mesh.bending_stiffness_Nm2, mesh.mass_per_length_kg_per_m,
                              {p.mast.tip_mass_kg, p.mast.tip_mass_kg * p.mast.tip_offset_m * p.mast.tip_offset_m}};
    const BeamMatrices b = AssembleCantilever(beam, mesh.elements);
    SparseModesOptions options;
    options.modes = beam_modes;
    SparseModes modes = LowestModes(b.stiffness, b.mass, options);
    if (!modes.success())
      throw std::runtime_error(std::string("FE maneuver: the beam's modes ended with ") + ToString(modes.termination));
    RefineEigenvaluesByEnergy(mesh, b.mass, &modes);
    shapes_ = modes.vectors;
    omega2_ = modes.eigenvalues;
    // Modal damping of the mast: 2 zeta omega_i on each beam mode.
    damping_ = 2.0 * damping_ratio * omega2_.cwiseMax(0.0).cwiseSqrt();
    r_ = beam_modes;
    n_ = r_ + 2;
    j_ = Eigen::MatrixXd::Zero(4, n_);
    j_.row(0).head(r_) = shapes_.row(DeflectionIndex(mesh.elements));
    j_.row(1).head(r_) = shapes_.row(SlopeIndex(mesh.elements));
    j_(2, r_) = 1.0;
    j_(3, r_ + 1) = 1.0;
    s_ = j_.topLeftCorner(2, r_);  // the top's deflection and slope per beam mode
    g_ = s_ * s_.transpose();
    top_ = {1.0, 0.0, p.mast.tip_offset_m, p.antenna.boom_length_m, p.antenna.dish_arm_length_m};
  }
  int size() const { return n_; }
  int beam_modes() const { return r_; }
  const Eigen::MatrixXd& shapes() const { return shapes_; }
  const Eigen::MatrixXd& top_map() const { return j_; }

  // M(p) and h(p, p') (the velocity terms), from Jets of AntennaMassMatrix.
  // The top body's M_top(q) and h_top(q, q') at q = J p, q' = J p'.
  LagrangeTerms TopTerms(const Eigen::Ref<const Eigen::VectorXd>& pos,
                         const Eigen::Ref<const Eigen::VectorXd>& vel) const {
    using Jet = ceres::Jet<double, 4>;
    // J = [[S, 0], [0, I]] (S: 2 x r): the products with J by its blocks,
    // into the caller's storage (no allocation in the right-hand side).
    const Eigen::Vector4d q(s_.row(0).dot(pos.head(r_)), s_.row(1).dot(pos.head(r_)), pos(r_), pos(r_ + 1));
    const Eigen::Vector4d qd(s_.row(0).dot(vel.head(r_)), s_.row(1).dot(vel.head(r_)), vel(r_), vel(r_ + 1));
    Vector4T<Jet> qj;
    for (int k = 0; k < 4; ++k) qj(k) = Jet(q(k), k);
    const Matrix4T<Jet> mj = AntennaMassMatrix(top_.Cast<Jet>(), p_.antenna, qj);
    Eigen::Matrix4d ma;
    std::array<Eigen::Matrix4d, 4> dm;
    for (int i = 0; i < 4; ++i) {
      for (int l = 0; l < 4; ++l) {
        ma(i, l) = mj(i, l).a;
        for (int k = 0; k < 4; ++k) dm[k](i, l) = mj(i, l).v[k];
      }
    }
    return LagrangeTermsFromDerivatives(ma, dm, qd);
  }

  void Terms(const Eigen::Ref<const Eigen::VectorXd>& pos, const Eigen::Ref<const Eigen::VectorXd>& vel,
             Eigen::MatrixXd* mass, Eigen::VectorXd* h) const {
    mass->resize(n_, n_);  // no-ops at the right size
    h->resize(n_);
    const LagrangeTerms top = TopTerms(pos, vel);
    // M = J^T M_top J + diag(I_r, 0): [[S^T A S + I, S^T B], [B^T S, C]].
    const Eigen::Matrix<double, 2, Eigen::Dynamic> as = top.mass.topLeftCorner<2, 2>() * s_;
    mass->topLeftCorner(r_, r_).noalias() = s_.transpose() * as;
    mass->topLeftCorner(r_, r_).diagonal().array() += 1.0;
    mass->topRightCorner(r_, 2).noalias() = s_.transpose() * top.mass.topRightCorner<2, 2>();
    mass->bottomLeftCorner(2, r_) = mass->topRightCorner(r_, 2).transpose();
    mass->bottomRightCorner<2, 2>() = top.mass.bottomRightCorner<2, 2>();
    h->head(r_).noalias() = s_.transpose() * top.velocity_terms.head<2>();
    h->tail<2>() = top.velocity_terms.tail<2>();
  }

  // p'' from M p'' = f, f = -h - K p - C p' + u e_th3, by M's structure
  // instead of an n x n factorisation: with y = S x_b the beam block gives
  // x_b = f_b - S^T (A y + B x_g), and y, x_g solve the 4 x 4 system
  //   [[I + G A, G B], [B^T, C]] [y; x_g] = [S f_b; f_g],  G = S S^T,
  // O(r) per call (Energy's assembled M is the check: the energy balance).
  template <typename Pos, typename Vel, typename Acc>
  void Accelerations(const Pos& pos, const Vel& vel, double torque_Nm, Acc&& acc) const {
    const LagrangeTerms top = TopTerms(pos, vel);
    const Eigen::Matrix2d a = top.mass.topLeftCorner<2, 2>(), b = top.mass.topRightCorner<2, 2>();
    const Eigen::Matrix2d c = top.mass.bottomRightCorner<2, 2>();
    // f_b = -S^T h_top,b - Omega^2 p_b - D p_b'; S f_b without forming f_b.
    const Eigen::Vector2d s_fb = -g_ * top.velocity_terms.head<2>() -
                                 s_ * (omega2_.cwiseProduct(pos.head(r_)) + damping_.cwiseProduct(vel.head(r_)));
    Eigen::Vector2d f_g = -top.velocity_terms.tail<2>();
    f_g(0) -= p_.gimbal.stiffness_Nm_per_rad * pos(r_) + p_.gimbal.damping_Nms_per_rad * vel(r_) - torque_Nm;
    f_g(1) -= p_.antenna.dish_stiffness_Nm_per_rad * pos(r_ + 1);
    Eigen::Matrix4d k;
    k.topLeftCorner<2, 2>() = Eigen::Matrix2d::Identity() + g_ * a;
    k.topRightCorner<2, 2>() = g_ * b;
    k.bottomLeftCorner<2, 2>() = b.transpose();
    k.bottomRightCorner<2, 2>() = c;
    Eigen::Vector4d rhs;
    rhs << s_fb, f_g;
    const Eigen::Vector4d yx = k.partialPivLu().solve(rhs);
    const Eigen::Vector2d coupling = a * yx.head<2>() + b * yx.tail<2>();
    acc.head(r_) = -omega2_.cwiseProduct(pos.head(r_)) - damping_.cwiseProduct(vel.head(r_)) -
                   s_.transpose() * (top.velocity_terms.head<2>() + coupling);
    acc.tail(2) = yx.tail<2>();
  }

  double Energy(const Eigen::VectorXd& pos, const Eigen::VectorXd& vel) const {
    Eigen::MatrixXd m;
    Eigen::VectorXd h;
    Terms(pos, vel, &m, &h);
    const double kinetic = 0.5 * vel.dot(m * vel);
    const double potential = 0.5 * pos.head(r_).dot(omega2_.cwiseProduct(pos.head(r_))) +
                             0.5 * p_.gimbal.stiffness_Nm_per_rad * pos(r_) * pos(r_) +
                             0.5 * p_.antenna.dish_stiffness_Nm_per_rad * pos(r_ + 1) * pos(r_ + 1);
    return kinetic + potential;
  }

 private:
  SystemParameters p_;
  Eigen::MatrixXd shapes_;  // 2n x r
  Eigen::VectorXd omega2_;
  Eigen::VectorXd damping_;  // 2 zeta omega_i of the beam modes
  Eigen::MatrixXd j_;
  Eigen::Matrix<double, 2, Eigen::Dynamic> s_;
  Eigen::Matrix2d g_;
  ModelGeometry<double> top_;
  int r_ = 0, n_ = 0;
};

}  // namespace

bool FeManeuverOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (beam_modes < 1 || beam_modes > kMaxManeuverBeamModes)
    return fail("maneuver_beam_modes: must be between 1 and " + std::to_string(kMaxManeuverBeamModes));
  if (!(structural_damping_ratio >= 0.0 && structural_damping_ratio < 1.0))
    return fail("structural_damping_ratio: must be in [0, 1)");
  return integrator.IsValid(error);
}

FeManeuverResult SimulateFeManeuver(const SystemParameters& p, const BeamMesh& mesh, const TorqueProfile& profile,
                                    double final_pitch_rad, const FeManeuverOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  if (!mesh.IsValid(&error)) throw std::invalid_argument("fe: " + error);
  if (!profile.IsValid(&error)) throw std::invalid_argument(error);
  if (profile.torques_Nm.empty()) throw std::invalid_argument("the FE slew needs a torque profile");
  if (options.beam_modes >= mesh.coordinates())
    throw std::invalid_argument("maneuver_beam_modes: the mesh has only " + std::to_string(mesh.coordinates()) +
                                " coordinates");
  const ManeuverModel model(p, mesh, options.beam_modes, options.structural_damping_ratio);
  const int n = model.size();
  FeManeuverResult out;
  out.end_time_s = profile.end_time_s();
  out.final_pitch_rad = final_pitch_rad;

  // The motor's torque by the profile (the 4-DOF simulation's convention,
  // sim/simulation.h: each switch time starts its segment); its virtual
  // work is u d(th3).
  const DynamicOdeSystem rhs = [&](const DynamicState& y, DynamicState& dy, double t) {
    const Eigen::Map<const Eigen::VectorXd> pos(y.data(), n), vel(y.data() + n, n);
    Eigen::Map<Eigen::VectorXd>(dy.data(), n) = vel;
    model.Accelerations(pos, vel, profile.TorqueAt(t), Eigen::Map<Eigen::VectorXd>(dy.data() + n, n));
  };
  // The outputs are the switch times: the energy balance is checked at each.
  const std::vector<double>& switches = profile.switch_times_s;
  const DynamicIntegrationResult run =
      Integrate(rhs, DynamicState(2 * n, 0.0), switches, switches, options.integrator);
  out.termination = run.termination;
  out.message = run.message;
  out.stats = run.stats;
  if (run.x.empty()) return out;
  const bool dissipative = p.gimbal.damping_Nms_per_rad != 0.0 || options.structural_damping_ratio != 0.0;
  double work = 0.0, worst = 0.0, largest = 0.0;
  for (size_t k = 0; k + 1 < run.x.size(); ++k) {
    work += profile.torques_Nm[k] * (run.x[k + 1][n - 2] - run.x[k][n - 2]);
    const Eigen::Map<const Eigen::VectorXd> pos(run.x[k + 1].data(), n), vel(run.x[k + 1].data() + n, n);
    const double energy = model.Energy(pos, vel);
    largest = std::max(largest, std::abs(energy));
    worst = std::max(worst, std::abs(energy - work));
  }
  out.energy_balance_error = !dissipative && largest > 0.0 ? worst / largest : 0.0;
  out.motor_work_J = work;
  {
    const Eigen::Map<const Eigen::VectorXd> pos(run.x.back().data(), n), vel(run.x.back().data() + n, n);
    out.final_energy_J = model.Energy(pos, vel);
  }
  const DynamicState& y = run.x.back();
  const Eigen::Map<const Eigen::VectorXd> pos(y.data(), n), vel(y.data() + n, n);
  // FeSystem's coordinates: the beam's 2n, then th3 - alpha and th4.
  const int r = model.beam_modes(), beam = mesh.coordinates();
  out.q = Eigen::VectorXd::Zero(beam + 2);
  out.qd = Eigen::VectorXd::Zero(beam + 2);
  out.q.head(beam) = model.shapes() * pos.head(r);
  out.qd.head(beam) = model.shapes() * vel.head(r);
  out.q(beam) = pos(r) - final_pitch_rad;
  out.qd(beam) = vel(r);
  out.q(beam + 1) = pos(r + 1);
  out.qd(beam + 1) = vel(r + 1);
  out.top_slope_rad = out.q(SlopeIndex(mesh.elements));
  out.gimbal_angle_rad = pos(r);
  return out;
}

FeClippedResponse SimulateFeClippedResponse(const FeModalModel& m, const Eigen::VectorXd& dish,
                                            const Vector8d& gains, const Eigen::VectorXd& eta0,
                                            const Eigen::VectorXd& eta0_rate, double saturation, double horizon_s,
                                            int samples, const IntegratorOptions& integrator) {
  const int r = m.modes();
  if (dish.size() != r || eta0.size() != r || eta0_rate.size() != r)
    throw std::invalid_argument("clipped response: sizes do not match the modal model");
  if (!(horizon_s > 0.0) || samples < 2 || !(saturation > 0.0))
    throw std::invalid_argument("clipped response: horizon, samples and saturation must be positive");
  std::string error;
  if (!integrator.IsValid(&error)) throw std::invalid_argument(error);
  const Eigen::RowVectorXd kd = gains.head<4>().transpose() * m.sensors, kv = gains.tail<4>().transpose() * m.sensors;
  auto torque_of = [&](const double* x) {
    const Eigen::Map<const Eigen::VectorXd> eta(x, r), rate(x + r, r);
    return std::clamp(-(kd.dot(eta) + kv.dot(rate)), -saturation, saturation);
  };
  const DynamicOdeSystem rhs = [&](const DynamicState& x, DynamicState& dx, double) {
    const Eigen::Map<const Eigen::VectorXd> eta(x.data(), r), rate(x.data() + r, r);
    const double u = torque_of(x.data());
    Eigen::Map<Eigen::VectorXd>(dx.data(), r) = rate;
    Eigen::Map<Eigen::VectorXd>(dx.data() + r, r) = -m.omega2.cwiseProduct(eta) - m.damping * rate + m.input * u;
  };
  DynamicState x0(static_cast<size_t>(2 * r));
  Eigen::Map<Eigen::VectorXd>(x0.data(), r) = eta0;
  Eigen::Map<Eigen::VectorXd>(x0.data() + r, r) = eta0_rate;
  std::vector<double> times(static_cast<size_t>(samples));
  for (int i = 0; i < samples; ++i) times[static_cast<size_t>(i)] = horizon_s * i / (samples - 1);
  const DynamicIntegrationResult run = Integrate(rhs, x0, times, {}, integrator);
  FeClippedResponse out;
  out.termination = run.termination;
  out.message = run.message;
  out.stats = run.stats;
  for (size_t k = 0; k < run.x.size(); ++k) {
    const double u = torque_of(run.x[k].data());
    out.t.push_back(run.t[k]);
    out.torque_Nm.push_back(u);
    out.dish_angle_rad.push_back(dish.dot(Eigen::Map<const Eigen::VectorXd>(run.x[k].data(), r)));
    out.peak_torque_Nm = std::max(out.peak_torque_Nm, std::abs(u));
    if (std::abs(u) >= saturation) out.saturated = true;
  }
  if (out.completed()) out.settling_time_s = SettlingTime(out.t, out.dish_angle_rad, 0.01);
  return out;
}

}  // namespace antenna
