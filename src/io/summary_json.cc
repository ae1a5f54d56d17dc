#include "io/summary_json.h"

#include <cstdio>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace antenna {
namespace {

using nlohmann::json;

json Complex(const std::complex<double>& z) { return json::array({z.real(), z.imag()}); }

json Matrix(const Eigen::Matrix4d& m) {
  json rows = json::array();
  for (int i = 0; i < 4; ++i) {
    json row = json::array();
    for (int j = 0; j < 4; ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

}  // namespace

json ToJson(const IdentifyJobResult& r) {
  json j;
  j["kind"] = "identify";
  const MastIdealization& ideal = r.idealization;
  j["cantilever"]["tip_mass_kg"] = ideal.tip_mass_kg;
  j["cantilever"]["tip_inertia_kgm2"] = ideal.tip_inertia_kgm2;
  j["cantilever"]["tip_offset_m"] = ideal.tip_offset_m;
  j["cantilever"]["mass_per_length_mode1_kg_per_m"] = ideal.mass_per_length_mode1;
  j["cantilever"]["mass_per_length_mode2_kg_per_m"] = ideal.mass_per_length_mode2;
  j["cantilever"]["mass_per_length_mean_kg_per_m"] = ideal.mass_per_length_mean;
  json cases = json::array();
  const TipCase& bare = r.cases.front();
  for (const TipCase& c : r.cases) {
    cases.push_back({{"tip_mass_kg", c.tip.mass_kg},
                     {"tip_inertia_kgm2", c.tip.inertia_kgm2},
                     {"omega_rad_s", {c.omega1_rad_s, c.omega2_rad_s}},
                     {"percent_of_bare", {100.0 * c.omega1_rad_s / bare.omega1_rad_s,
                                          100.0 * c.omega2_rad_s / bare.omega2_rad_s}}});
  }
  j["cantilever"]["cases"] = cases;
  j["cantilever"]["crossover_x_over_L"] = r.crossover_x_over_L;
  j["cantilever"]["crossover_bare_x_over_L"] = r.crossover_bare_x_over_L;

  j["identification"]["fixed"] = {{"length_m", r.mast.length_m},
                                  {"mass_per_length_kg_per_m", r.mast.mass_per_length_kg_per_m},
                                  {"tip_mass_kg", r.mast.tip_mass_kg},
                                  {"tip_offset_m", r.mast.tip_offset_m}};
  j["identification"]["targets"] = {{"omega1_rad_s", r.targets.omega1_rad_s},
                                    {"omega2_rad_s", r.targets.omega2_rad_s},
                                    {"crossover_x_over_L", r.targets.crossover_x_over_L}};
  const MastIdentificationSummary& s = r.identification;
  j["identification"]["termination"] =
      s.termination == IdentificationTermination::kConverged ? "converged" : "no_root";
  j["identification"]["message"] = s.message;
  j["identification"]["starts"] = s.starts;
  j["identification"]["converged_starts"] = s.converged_starts;
  j["identification"]["iterations"] = s.total_iterations;
  j["identification"]["selection_reason"] = s.selection_reason;
  j["identification"]["selected"] = s.selected;
  json roots = json::array();
  for (const MastRoot& root : s.roots) {
    roots.push_back({{"lambda1_Nm_per_rad", root.lambda1_Nm_per_rad},
                     {"lambda2_Nm_per_rad", root.lambda2_Nm_per_rad},
                     {"R", root.length_ratio},
                     {"residual", root.residual},
                     {"residuals", {root.residuals(0), root.residuals(1), root.residuals(2)}},
                     {"starts", root.starts},
                     {"mode1_angle_ratio", root.mode1_angle_ratio},
                     {"joint_x_over_L", root.joint_x_over_L},
                     {"mode1_joint_deflection", root.mode1_joint_deflection},
                     {"mode1_shape_mismatch", root.mode1_shape_mismatch}});
  }
  j["mast"]["roots"] = roots;
  if (s.selected >= 0) {
    const MastRoot& sel = s.roots[s.selected];
    j["mast"]["lambda1_Nm_per_rad"] = sel.lambda1_Nm_per_rad;
    j["mast"]["lambda2_Nm_per_rad"] = sel.lambda2_Nm_per_rad;
    j["mast"]["R"] = sel.length_ratio;
  } else {
    j["mast"]["lambda1_Nm_per_rad"] = nullptr;
    j["mast"]["lambda2_Nm_per_rad"] = nullptr;
    j["mast"]["R"] = nullptr;
  }
  return j;
}

json ToJson(const ModesJobResult& r) {
  json j;
  j["kind"] = "modes";
  j["variant"] = ToString(r.variant);
  j["pitch_angle_rad"] = r.system.pitch_angle_rad;
  j["system"]["mass_kgm2"] = Matrix(r.system.mass);
  j["system"]["stiffness_Nm_per_rad"] = Matrix(r.system.stiffness);
  j["system"]["damping_Nms_per_rad"] = Matrix(r.system.damping);
  j["system"]["input"] = {r.system.input(0), r.system.input(1), r.system.input(2),
                          r.system.input(3)};
  const ModalAnalysis& a = r.analysis;
  json eig = json::array();
  for (Eigen::Index k = 0; k < a.eigenvalues.size(); ++k) eig.push_back(Complex(a.eigenvalues(k)));
  j["eigenvalues"] = eig;
  j["eigenvalue_real_part_sum"] = a.real_part_sum;
  json modes = json::array();
  for (const Mode& m : a.modes) {
    json shape = json::array();
    for (Eigen::Index i = 0; i < m.shape.size(); ++i) shape.push_back(Complex(m.shape(i)));
    modes.push_back({{"kind", ToString(m.kind)},
                     {"omega_rad_s", m.omega_rad_s},
                     {"frequency_hz", m.omega_rad_s / (2.0 * std::numbers::pi)},
                     {"natural_frequency_rad_s", m.natural_frequency_rad_s},
                     {"damping_ratio", m.damping_ratio},
                     {"eigenvalue", Complex(m.eigenvalue)},
                     {"eigenvalues",
                      {Complex(a.eigenvalues(m.index)), Complex(a.eigenvalues(m.partner_index))}},
                     {"left_vector_normalized", static_cast<bool>(a.normalized[m.index])},
                     {"shape", shape}});
  }
  j["modes"] = modes;
  return j;
}

namespace {

json StateJson(const State& x) { return json(std::vector<double>(x.begin(), x.end())); }

json IntegratorJson(const IntegratorOptions& o, const IntegrationResult& r) {
  return {{"name", ToString(o.method)},
          {"rtol", o.relative_tolerance},
          {"atol", o.absolute_tolerance},
          {"max_steps", o.max_steps},
          {"steps", r.stats.steps},
          {"rhs_evaluations", r.stats.rhs_evaluations},
          {"termination", ToString(r.termination)},
          {"message", r.message}};
}

}  // namespace

json ToJson(const ManeuverJobResult& r, const IntegratorOptions& integrator) {
  json j;
  j["kind"] = "maneuver";
  j["variant"] = ToString(r.variant);
  j["rigid_inertia_kgm2"] = r.rigid_inertia_kgm2;
  j["profile"] = {{"switch_times_s", r.profile.switch_times_s}, {"torques_Nm", r.profile.torques_Nm}};
  j["tau1_s"] = r.tau1_s;
  j["tau2_s"] = r.tau2_s;
  j["state_at"]["tau1"] = StateJson(r.at_tau1);
  j["state_at"]["tau2"] = StateJson(r.at_tau2);
  const IntegrationResult& traj = r.simulation.integration;
  j["final"]["t_s"] = traj.t.empty() ? 0.0 : traj.t.back();
  j["final"]["state"] = traj.x.empty() ? json() : StateJson(traj.x.back());
  j["energy"]["at_tau2_J"] = r.energy_at_tau2_J;
  for (size_t i = 0; i < traj.t.size(); ++i) {
    if (traj.t[i] == r.tau1_s) j["energy"]["vibrational_at_tau1_J"] = r.vibrational_energy_J[i];
    if (traj.t[i] == r.tau2_s) j["energy"]["vibrational_at_tau2_J"] = r.vibrational_energy_J[i];
  }
  j["energy"]["relative_drift_after_maneuver"] = r.relative_energy_drift_after_maneuver;
  j["energy"]["balance_error"] = r.energy_balance_error;
  double peak[4] = {0, 0, 0, 0}, peak_te = 0.0;
  for (size_t i = 0; i < traj.x.size(); ++i) {
    peak[0] = std::max(peak[0], std::abs(traj.x[i][0]));
    peak[1] = std::max(peak[1], std::abs(traj.x[i][1]));
    peak[2] = std::max(peak[2], std::abs(traj.x[i][2] - r.rigid_pitch[i].angle_rad));
    peak[3] = std::max(peak[3], std::abs(traj.x[i][3]));
    peak_te = std::max(peak_te, r.vibrational_energy_J[i]);
  }
  j["peaks"] = {{"theta1_rad", peak[0]}, {"theta2_rad", peak[1]},
                {"theta3_minus_alpha_rad", peak[2]}, {"theta4_rad", peak[3]},
                {"vibrational_energy_J", peak_te}};
  double peak_m1 = 0.0, th4_static = 0.0;
  for (const GimbalLoads& g : r.loads) {
    peak_m1 = std::max(peak_m1, std::abs(g.base_moment_Nm));
    th4_static = std::max(th4_static, std::abs(g.theta4_static_rad));
  }
  j["static"] = {{"peak_base_moment_Nm", peak_m1}, {"theta4_static_rad", th4_static}};
  j["integrator"] = IntegratorJson(integrator, traj);
  j["termination"] = ToString(traj.termination);
  j["job_wall_time_s"] = r.wall_time_s;
  j["simulation_wall_time_s"] = r.simulation_wall_time_s;
  return j;
}

json ToJson(const ResponseJobResult& r, const IntegratorOptions& integrator) {
  json j;
  j["kind"] = "response";
  j["variant"] = ToString(r.variant);
  j["plant"] = r.plant == ResponseJobInput::Plant::kLinear ? "linear" : "nonlinear";
  j["pitch_angle_rad"] = r.pitch_angle_rad;
  j["peak_torque_Nm"] = r.peak_torque_Nm;
  j["peak_dish_angle_rad"] = r.peak_dish_angle_rad;
  if (r.settling_time_s >= 0.0) {
    j["settling_time_s"] = r.settling_time_s;
    j["settled"] = true;
  } else {
    j["settling_time_s"] = nullptr;
    j["settled"] = false;
    j["settling_note"] = "the dish angle does not stay below 1 % of its peak within the horizon";
  }
  j["final_energy_J"] = r.final_energy_J;
  j["initial_energy_J"] = r.simulation.energy_J.empty() ? 0.0 : r.simulation.energy_J.front();
  j["saturated"] = r.saturated;
  const IntegrationResult& traj = r.simulation.integration;
  j["final"]["state"] = traj.x.empty() ? json() : StateJson(traj.x.back());
  j["integrator"] = IntegratorJson(integrator, traj);
  j["termination"] = ToString(traj.termination);
  j["job_wall_time_s"] = r.wall_time_s;
  return j;
}

namespace {

json Vec(const Vector8d& v) { return json(std::vector<double>(v.data(), v.data() + 8)); }

json VerificationJson(const ResponseJobResult& r) {
  json j = {{"peak_torque_Nm", r.peak_torque_Nm},
            {"peak_dish_angle_rad", r.peak_dish_angle_rad},
            {"final_energy_J", r.final_energy_J},
            {"saturated", r.saturated},
            {"termination", ToString(r.simulation.integration.termination)}};
  j["settling_time_s"] = r.settling_time_s >= 0 ? json(r.settling_time_s) : json();
  return j;
}

}  // namespace

json ToJson(const DesignJobResult& r) {
  json j;
  j["kind"] = "design";
  j["variant"] = ToString(r.variant);
  j["method"] = r.method;
  j["solver"] = r.solver;
  j["success"] = r.success;
  j["termination"] = r.termination;
  j["message"] = r.message;
  j["iterations"] = r.iterations;
  j["evaluations"] = r.evaluations;
  j["design_wall_time_s"] = r.design_wall_time_s;
  j["gains"]["report_units"] = Vec(r.gains_report);
  j["gains"]["si"] = Vec(r.gains_si);
  json eig = json::array();
  for (const auto& l : r.closed_loop.eigenvalues) eig.push_back(Complex(l));
  j["closed_loop"]["eigenvalues"] = eig;
  j["closed_loop"]["damping_ratios"] = r.closed_loop.damping_ratios;
  j["closed_loop"]["omega_rad_s"] = r.closed_loop.omega_rad_s;
  j["closed_loop"]["slowest_decay_rate_per_s"] = r.closed_loop.slowest_decay_rate_per_s;
  j["closed_loop"]["stable"] = r.closed_loop.stable;
  j["peak_torque_Nm"] = r.linear.peak_torque_Nm;
  j["settling_time_s"] = r.linear.settling_time_s >= 0 ? json(r.linear.settling_time_s) : json();
  j["constraint_violation"] = r.constraint_violation;
  j["solver_termination"] = r.solver_termination;
  j["verification"]["linear"] = VerificationJson(r.linear);
  j["verification"]["nonlinear_clipped"] = VerificationJson(r.nonlinear);
  if (r.method == "eigop") {
    json steps = json::array();
    for (const EigopStep& s : r.eigop.history) {
      steps.push_back({{"alpha", s.alpha}, {"iterations", s.iterations}, {"error", s.error},
                       {"gains", Vec(s.gains)}});
    }
    j["eigop"]["history"] = steps;
    j["eigop"]["target"] = r.eigop.target;
    j["eigop"]["achieved"] = r.eigop.achieved;
  }
  return j;
}

std::string DesignCsv(const DesignJobResult& r) {
  std::ostringstream os;
  os << "t_s,dish_angle_linear_rad,torque_linear_Nm,energy_linear_J,"
        "dish_angle_nonlinear_rad,torque_nonlinear_Nm,energy_nonlinear_J\n";
  const auto& a = r.linear;
  const auto& b = r.nonlinear;
  const size_t n = std::min(a.dish_angle_rad.size(), b.dish_angle_rad.size());
  for (size_t i = 0; i < n; ++i) {
    os << Num(a.simulation.integration.t[i]) << "," << Num(a.dish_angle_rad[i]) << ","
       << Num(a.simulation.torque_Nm[i]) << "," << Num(a.simulation.energy_J[i]) << ","
       << Num(b.dish_angle_rad[i]) << "," << Num(b.simulation.torque_Nm[i]) << ","
       << Num(b.simulation.energy_J[i]) << "\n";
  }
  return os.str();
}

std::string ManeuverCsv(const ManeuverJobResult& r) {
  std::ostringstream os;
  os << "t_s,th1_rad,th2_rad,th3_rad,th4_rad,th1d_rad_s,th2d_rad_s,th3d_rad_s,th4d_rad_s,"
        "torque_Nm,alpha_rad,alphad_rad_s,energy_J,vibrational_energy_J,"
        "fx_N,fy_N,gimbal_moment_Nm,base_moment_Nm,joint_moment_Nm,"
        "th1_static_rad,th2_static_rad,th4_static_rad\n";
  const IntegrationResult& traj = r.simulation.integration;
  for (size_t i = 0; i < traj.t.size(); ++i) {
    os << Num(traj.t[i]);
    for (double v : traj.x[i]) os << "," << Num(v);
    const GimbalLoads& g = r.loads[i];
    os << "," << Num(r.simulation.torque_Nm[i]) << "," << Num(r.rigid_pitch[i].angle_rad) << ","
       << Num(r.rigid_pitch[i].rate_rad_s) << "," << Num(r.simulation.energy_J[i]) << ","
       << Num(r.vibrational_energy_J[i]) << "," << Num(g.fx_N) << "," << Num(g.fy_N) << ","
       << Num(g.moment_Nm) << "," << Num(g.base_moment_Nm) << "," << Num(g.joint_moment_Nm)
       << "," << Num(g.theta1_static_rad) << "," << Num(g.theta2_static_rad) << ","
       << Num(g.theta4_static_rad) << "\n";
  }
  return os.str();
}

std::string ResponseCsv(const ResponseJobResult& r) {
  std::ostringstream os;
  os << "t_s,th1_rad,th2_rad,th3_dev_rad,th4_rad,th1d_rad_s,th2d_rad_s,th3d_rad_s,th4d_rad_s,"
        "torque_Nm,energy_J,dish_angle_rad\n";
  const IntegrationResult& traj = r.simulation.integration;
  for (size_t i = 0; i < traj.t.size(); ++i) {
    os << Num(traj.t[i]);
    for (double v : traj.x[i]) os << "," << Num(v);
    os << "," << Num(r.simulation.torque_Nm[i]) << "," << Num(r.simulation.energy_J[i]) << ","
       << Num(r.dish_angle_rad[i]) << "\n";
  }
  return os.str();
}

std::string EigenvaluesCsv(const ModesJobResult& r) {
  const ModalAnalysis& a = r.analysis;
  std::vector<int> mode_of(a.eigenvalues.size(), -1);
  for (size_t m = 0; m < a.modes.size(); ++m) {
    mode_of[a.modes[m].index] = static_cast<int>(m) + 1;
    mode_of[a.modes[m].partner_index] = static_cast<int>(m) + 1;
  }
  std::ostringstream os;
  os << "index,real_per_s,imag_rad_s,mode,mode_kind,omega_rad_s,damping_ratio\n";
  for (Eigen::Index k = 0; k < a.eigenvalues.size(); ++k) {
    const int m = mode_of[k];
    os << k << "," << Num(a.eigenvalues(k).real()) << "," << Num(a.eigenvalues(k).imag()) << ","
       << m << ",";
    if (m > 0) {
      const Mode& mode = a.modes[m - 1];
      os << ToString(mode.kind) << "," << Num(mode.omega_rad_s) << "," << Num(mode.damping_ratio);
    } else {
      os << ",,";
    }
    os << "\n";
  }
  return os.str();
}

std::string RootsCsv(const IdentifyJobResult& r) {
  std::ostringstream os;
  os << "root,lambda1_Nm_per_rad,lambda2_Nm_per_rad,R,max_residual,starts,selected\n";
  const MastIdentificationSummary& s = r.identification;
  for (size_t i = 0; i < s.roots.size(); ++i) {
    const MastRoot& root = s.roots[i];
    os << i << "," << Num(root.lambda1_Nm_per_rad) << "," << Num(root.lambda2_Nm_per_rad) << ","
       << Num(root.length_ratio) << "," << Num(root.residual) << "," << root.starts << ","
       << (static_cast<int>(i) == s.selected ? "yes" : "no") << "\n";
  }
  return os.str();
}

std::string TipCasesCsv(const IdentifyJobResult& r) {
  std::ostringstream os;
  os << "tip_mass_kg,tip_inertia_kgm2,omega1_rad_s,omega2_rad_s\n";
  for (const TipCase& c : r.cases) {
    os << Num(c.tip.mass_kg) << "," << Num(c.tip.inertia_kgm2) << "," << Num(c.omega1_rad_s)
       << "," << Num(c.omega2_rad_s) << "\n";
  }
  return os.str();
}

}  // namespace antenna
