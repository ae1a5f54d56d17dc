#include "kinds/maneuver_kind.h"

#include <numbers>
#include <sstream>

#include "io/json_format.h"
#include "kinds/option_reading.h"
#include "kinds/problem.h"
#include "kinds/problem_reading.h"
#include "kinds/kind_support.h"

namespace antenna {
namespace {

using nlohmann::json;

json Summary(const ManeuverJobResult& r, const IntegratorOptions& integrator) {
  json j;
  j["variant"] = ToString(r.variant);
  j["rigid_inertia_kgm2"] = r.rigid_inertia_kgm2;
  j["profile"] = {{"switch_times_s", r.profile.switch_times_s}, {"torques_Nm", r.profile.torques_Nm}};
  j["tau1_s"] = r.tau1_s;
  j["tau2_s"] = r.tau2_s;
  // A state the run did not reach is absent, never zeros.
  if (r.at_tau1) j["state_at"]["tau1"] = StateJson(*r.at_tau1);
  if (r.at_tau2) j["state_at"]["tau2"] = StateJson(*r.at_tau2);
  const IntegrationResult& traj = r.simulation.integration;
  if (!traj.t.empty()) {
    j["final"]["t_s"] = traj.t.back();
    j["final"]["state"] = StateJson(traj.x.back());
  }
  if (r.energy_at_tau2_J) j["energy"]["at_tau2_J"] = *r.energy_at_tau2_J;
  for (size_t i = 0; i < traj.t.size(); ++i) {
    if (traj.t[i] == r.tau1_s) j["energy"]["vibrational_at_tau1_J"] = r.vibrational_energy_J[i];
    if (traj.t[i] == r.tau2_s) j["energy"]["vibrational_at_tau2_J"] = r.vibrational_energy_J[i];
  }
  if (r.relative_energy_drift_after_maneuver) {
    j["energy"]["relative_drift_after_maneuver"] = *r.relative_energy_drift_after_maneuver;
  }
  if (!traj.t.empty()) j["energy"]["balance_error"] = r.energy_balance_error;
  const ManeuverPeaks& p = r.peaks;
  j["peaks"] = {{"theta1_rad", p.theta1_rad}, {"theta2_rad", p.theta2_rad},
                {"theta3_minus_alpha_rad", p.theta3_minus_alpha_rad}, {"theta4_rad", p.theta4_rad},
                {"vibrational_energy_J", p.vibrational_energy_J}};
  j["static"] = {{"peak_base_moment_Nm", p.static_base_moment_Nm}, {"theta4_static_rad", p.static_theta4_rad}};
  if (r.shuttle) {
    const auto& s = *r.shuttle;
    json b = {{"theta1_amplitude_after_tau2_rad", s.theta1_after_tau2.amplitude},
              {"theta1_period_after_tau2_s", s.theta1_after_tau2.period_s},
              {"theta1_upward_crossings_after_tau2", s.theta1_after_tau2.upward_crossings},
              {"shuttle_rotation_amplitude_rad", s.rotation_amplitude_rad},
              {"base_moment_after_tau2_Nm", s.base_moment_after_tau2_Nm},
              {"base_moment_max_Nm", s.base_moment_max_Nm}};
    if (s.rotation_from_given_rad) b["shuttle_rotation_from_given_readings_rad"] = *s.rotation_from_given_rad;
    j["appendix_b"] = b;
  }
  const AccelerometerCheck& a = r.accelerometers;
  j["appendix_c"] = {{"crossover_m", r.sensors.crossover_m},
                     {"max_theta1dd_rad_s2", a.max_theta1dd_rad_s2},
                     {"max_theta2dd_rad_s2", a.max_theta2dd_rad_s2},
                     {"max_theta1dd_error_rad_s2", a.max_theta1dd_error_rad_s2},
                     {"max_theta2dd_error_rad_s2", a.max_theta2dd_error_rad_s2}};
  j["integrator"] = IntegratorJson(integrator, traj);
  j["job_wall_time_s"] = r.wall_time_s;
  j["simulation_wall_time_s"] = r.simulation_wall_time_s;
  return j;
}

std::string ManeuverCsv(const ManeuverJobResult& r) {
  std::ostringstream os;
  os << "t_s,th1_rad,th2_rad,th3_rad,th4_rad,th1d_rad_s,th2d_rad_s,th3d_rad_s,th4d_rad_s,"
        "torque_Nm,alpha_rad,alphad_rad_s,energy_J,vibrational_energy_J,"
        "fx_N,fy_N,gimbal_moment_Nm,base_moment_Nm,joint_moment_Nm,"
        "th1_static_rad,th2_static_rad,th4_static_rad\n";
  const IntegrationResult& traj = r.simulation.integration;
  for (size_t i = 0; i < traj.t.size(); ++i) {
    os << CsvNumber(traj.t[i]);
    for (double v : traj.x[i]) os << "," << CsvNumber(v);
    const GimbalLoads& g = r.loads[i];
    for (double v : {r.simulation.torque_Nm[i], r.rigid_pitch[i].angle_rad, r.rigid_pitch[i].rate_rad_s,
                     r.simulation.energy_J[i], r.vibrational_energy_J[i], g.fx_N, g.fy_N, g.moment_Nm,
                     g.base_moment_Nm, g.joint_moment_Nm, g.theta1_static_rad, g.theta2_static_rad,
                     g.theta4_static_rad}) {
      os << "," << CsvNumber(v);
    }
    os << "\n";
  }
  return os.str();
}

std::vector<PlotSpec> Plots() {
  const double urad = 1e6;
  // Columns of ManeuverCsv: 1 t, 2-5 th1..th4, 6-9 rates, 10 torque,
  // 11 alpha, 12 alpha', 13 E, 14 TE', 15 Fx, 16 Fy, 17 M, 18 M1, 19 M2,
  // 20-22 static th1, th2, th4.
  return {
      {"theta1", "Diagrams 3.1 / 3.32: Theta1, dynamic and static", "Theta1 [urad]",
       {{2, urad, "dynamic"}, {20, urad, "static (G_FORCES)", true}}},
      {"theta2", "Diagrams 3.2 / 3.33: Theta2, dynamic and static", "Theta2 [urad]",
       {{3, urad, "dynamic"}, {21, urad, "static (G_FORCES)", true}}},
      {"theta3", "Diagram 3.3: Theta3 and the rigid pitch angle alpha", "angle [rad]",
       {{4, 1.0, "Theta3"}, {11, 1.0, "alpha (3.1)", true}}},
      {"theta3_rate", "Diagram 3.4: angular velocity Theta3'", "Theta3' [rad/s]",
       {{8, 1.0, "Theta3'"}, {12, 1.0, "alpha'", true}}},
      {"theta4", "Diagrams 3.5 / 3.34: Theta4, dynamic and static", "Theta4 [urad]",
       {{5, urad, "dynamic"}, {22, urad, "static (3.61)", true}}},
      {"energy", "Diagram 3.6: vibrational energy TE' = T + V - I_A alpha'^2/2", "energy [J]",
       {{14, 1.0, "TE'"}}},
      {"gimbal_forces", "Figs. 3.26-3.28: rigid-body gimbal forces and torque", "force [N], torque [Nm]",
       {{15, 1.0, "F_x [N]"}, {16, 1.0, "F_y [N]"}, {17, 1.0, "M [Nm]", true}}},
      {"mast_moments", "Figs. 3.30-3.31: static moments at the mast springs", "moment [Nm]",
       {{18, 1.0, "M1 (base)"}, {19, 1.0, "M2 (joint)", true}}},
  };
}

}  // namespace

ManeuverKind::Input ManeuverKind::Read(YamlMap& top) {
  Input in;
  in.integrator = ReadIntegrator(top);
  YamlMap m = top.Map("maneuver");
  YamlMap prof = m.Map("profile");
  ProfileSpec& p = in.profile;
  const std::string type = prof.Choice("type", {"bang_bang", "bang_coast_bang", "piecewise"});
  if (type == "bang_bang") {
    p.type = ProfileSpec::Type::kBangBang;
    p.torque_Nm = prof.Number("torque_Nm", p.torque_Nm);
    p.angle_rad = ReadAngleDeg(prof, "angle_deg", 90.0);
  } else if (type == "bang_coast_bang") {
    p.type = ProfileSpec::Type::kBangCoastBang;
    p.torque_Nm = prof.Number("torque_Nm", p.torque_Nm);
    p.switch_off_s = prof.Number("switch_off_s");  // required: no invented default
    p.switch_on_s = prof.Number("switch_on_s");
  } else {
    p.type = ProfileSpec::Type::kPiecewise;
    p.piecewise.switch_times_s = {0.0};
    for (YamlMap& seg : prof.MapList("segments")) {
      p.piecewise.switch_times_s.push_back(seg.Number("until_s"));
      p.piecewise.torques_Nm.push_back(seg.Number("torque_Nm"));
      seg.RejectUnknownKeys();
    }
  }
  prof.RejectUnknownKeys();
  ReadOptions(m, ManeuverOptionSchema(), &in);
  if (m.Has("initial_state")) in.initial_state = ReadState(m, "initial_state");
  if (auto b = m.OptionalMap("appendix_b")) {
    in.shuttle_inertia_kgm2 = b->Number("shuttle_inertia_kgm2", in.shuttle_inertia_kgm2);
    if (b->Has("theta1_amplitude_rad")) in.given_theta1_amplitude_rad = b->Number("theta1_amplitude_rad");
    if (b->Has("period_s")) in.given_period_s = b->Number("period_s");
    b->RejectUnknownKeys();
  }
  m.RejectUnknownKeys();
  Validate(in, top);
  return in;
}

JobOutcome ManeuverKind::Run(const Problem& problem, const Input& input, const RunControl& control) {
  const AntennaModel model = MakeModel(problem, 0.0);
  Input in = input;
  in.integrator.control = &control;
  const ManeuverJobResult r = RunManeuverJob(model, in);
  JobOutcome out;
  out.summary = Summary(r, in.integrator);
  out.summary["resolved_options"] = {{"maneuver", OptionsJson(ManeuverOptionSchema(), in)},
                                     {"integrator", OptionsJson(IntegratorOptionSchema(), in.integrator)}};
  out.tables.emplace_back("maneuver.csv", ManeuverCsv(r));
  out.plot_csv = "maneuver.csv";
  out.plots = Plots();
  SetIntegrationEnding(r.simulation.integration, "the maneuver simulation", &out);
  return out;
}

}  // namespace antenna
