#include "kinds/response_kind.h"

#include <sstream>

#include "io/json_format.h"
#include "kinds/option_reading.h"
#include "kinds/problem.h"
#include "kinds/problem_reading.h"
#include "kinds/kind_support.h"

namespace antenna {
namespace {

using nlohmann::json;

json Summary(const ResponseJobResult& r, const IntegratorOptions& integrator) {
  json j;
  j["variant"] = ToString(r.variant);
  j["plant"] = r.plant == ResponseJobInput::Plant::kLinear ? "linear" : "nonlinear";
  j["pitch_angle_rad"] = r.pitch_angle_rad;
  j["peak_torque_Nm"] = r.peak_torque_Nm;
  j["peak_dish_angle_rad"] = r.peak_dish_angle_rad;
  if (r.settling_time_s >= 0.0) {
    j["settling_time_s"] = r.settling_time_s;
    j["settled"] = true;
  } else {
    j["settled"] = false;
    j["settling_note"] = r.completed()
                             ? "the dish angle does not stay below 1 % of its peak within the horizon"
                             : "the simulation did not complete";
  }
  const IntegrationResult& traj = r.simulation.integration;
  if (!traj.t.empty()) {
    j["initial_energy_J"] = r.simulation.energy_J.front();
    j["final_energy_J"] = r.simulation.energy_J.back();
    j["final"]["t_s"] = traj.t.back();
    j["final"]["state"] = StateJson(traj.x.back());
  }
  j["saturated"] = r.saturated;
  j["integrator"] = IntegratorJson(integrator, traj);
  j["job_wall_time_s"] = r.wall_time_s;
  return j;
}

std::string ResponseCsv(const ResponseJobResult& r) {
  std::ostringstream os;
  os << "t_s,th1_rad,th2_rad,th3_dev_rad,th4_rad,th1d_rad_s,th2d_rad_s,th3d_rad_s,th4d_rad_s,"
        "torque_Nm,energy_J,dish_angle_rad\n";
  const IntegrationResult& traj = r.simulation.integration;
  for (size_t i = 0; i < traj.t.size(); ++i) {
    os << CsvNumber(traj.t[i]);
    for (double v : traj.x[i]) os << "," << CsvNumber(v);
    os << "," << CsvNumber(r.simulation.torque_Nm[i]) << "," << CsvNumber(r.simulation.energy_J[i]) << ","
       << CsvNumber(r.dish_angle_rad[i]) << "\n";
  }
  return os.str();
}

std::vector<PlotSpec> Plots() {
  const double urad = 1e6;
  // Columns of ResponseCsv: 1 t, 2-5 th1, th2, th3 - alpha, th4, 6-9 rates,
  // 10 torque, 11 energy, 12 dish angle.
  return {
      {"theta1", "Theta1", "Theta1 [urad]", {{2, urad, "Theta1"}}},
      {"theta2", "Theta2", "Theta2 [urad]", {{3, urad, "Theta2"}}},
      {"theta3", "Theta3 - alpha", "Theta3 - alpha [urad]", {{4, urad, "Theta3 - alpha"}}},
      {"theta4", "Theta4", "Theta4 [urad]", {{5, urad, "Theta4"}}},
      {"energy", "total energy T + V", "energy [J]", {{11, 1.0, "T + V"}}},
      {"torque", "gimbal motor torque", "torque [Nm]", {{10, 1.0, "u"}}},
      {"dish_angle", "dish vibration Theta2 + (Theta3 - alpha) + Theta4", "angle [urad]", {{12, urad, "dish"}}},
  };
}

}  // namespace

ResponseKind::Input ResponseKind::Read(YamlMap& top) {
  Input in;
  in.integrator = ReadIntegrator(top);
  YamlMap m = top.Map("response");  // required: a response needs its initial state
  const std::string plant = m.Choice("plant", {"linear", "nonlinear"}, "linear");
  in.plant = plant == "linear" ? ResponseJobInput::Plant::kLinear : ResponseJobInput::Plant::kNonlinear;
  in.pitch_angle_rad = ReadAngleDeg(m, "pitch_angle_deg", 90.0);
  in.initial_deviation = ReadState(m, "initial_state");  // required: a zero state is no response
  ReadOptions(m, ResponseOptionSchema(), &in);
  if (auto g = m.OptionalMap("gains")) {
    std::vector<std::string> units;
    for (const auto& entry : kGainUnitNames.entries) units.emplace_back(entry.second);
    in.gain_units = *kGainUnitNames.Parse(g->Choice("units", units));
    in.gains = ReadGains(*g, "values");
    g->RejectUnknownKeys();
  }
  if (m.Has("saturation_Nm")) in.saturation_Nm = m.Number("saturation_Nm");
  m.RejectUnknownKeys();
  Validate(in, top);
  return in;
}

JobOutcome ResponseKind::Run(const Problem& problem, const Input& input, const RunControl& control) {
  const AntennaModel model = MakeModel(problem, input.pitch_angle_rad);
  Input in = input;
  in.integrator.control = &control;
  JobOutcome out;
  if (in.gains) {
    Vector8d si;
    std::string error;
    if (!GainsInSi(model, *in.gains, in.gain_units, &si, &error)) throw JobInputError("response.gains.values", error);
    in.gains_si = si;
    out.summary["gains"]["units_given"] = kGainUnitNames.Name(in.gain_units);
    out.summary["gains"]["report_units"] = VectorJson(si / model.normalization_kgm2());
    out.summary["gains"]["si"] = VectorJson(si);
    out.summary["controller"] = StateFeedbackJson(si);
  }
  const ResponseJobResult r = RunResponseJob(model, in);
  out.summary.update(Summary(r, in.integrator));
  out.summary["resolved_options"] = {{"response", OptionsJson(ResponseOptionSchema(), in)},
                                     {"integrator", OptionsJson(IntegratorOptionSchema(), in.integrator)}};
  out.tables.emplace_back("response.csv", ResponseCsv(r));
  out.plot_csv = "response.csv";
  out.plots = Plots();
  SetIntegrationEnding(r.simulation.integration, "the response simulation", &out);
  return out;
}

}  // namespace antenna
