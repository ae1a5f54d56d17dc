#include "kinds/slew_kind.h"

#include <cmath>
#include <sstream>

#include "io/json_format.h"
#include "kinds/option_reading.h"
#include "kinds/problem.h"
#include "kinds/problem_reading.h"
#include "kinds/kind_support.h"

namespace antenna {
namespace {

using nlohmann::json;

json Summary(const SlewJobInput& in, const SlewJobResult& r) {
  json j;
  j["variant"] = ToString(r.variant);
  j["profile"] = {{"type", kSlewProfileKindNames.Name(in.profile)},
                  {"switch_times_s", r.profile.switch_times_s},
                  {"torques_Nm", r.profile.torques_Nm}};
  if (in.profile == SlewProfileKind::kCoast) j["profile"]["coast_s"] = r.coast_s;
  if (in.profile == SlewProfileKind::kSymmetricSwitches) {
    j["profile"]["fractions"] = in.switch_fractions;
    j["profile"]["angle_trim_rad"] = in.angle_trim_rad;
    j["profile"]["angle_trim_urad"] = 1e6 * in.angle_trim_rad;
    j["profile"]["middle_shift_s"] = in.middle_shift_s;
  }
  if (r.shaper) {
    std::vector<std::string> kinds;
    for (ShaperKind k : in.mode_shapers) kinds.emplace_back(kShaperKindNames.Name(k));
    j["profile"]["shaper"] = {{"kind", in.mode_shapers.empty() ? std::string(kShaperKindNames.Name(in.shaper))
                                                                : std::string("per mode")},
                              {"modes_rad_s", r.shaped_modes_rad_s},
                              {"kinds", kinds},
                              {"impulse_times_s", r.shaper->times_s},
                              {"impulse_amplitudes", r.shaper->amplitudes},
                              {"duration_s", r.shaper->duration_s()}};
  }
  j["mode_frequencies_rad_s"] = r.mode_frequencies_rad_s;
  j["slew_end_s"] = r.slew_end_s;
  j["band_rad"] = in.band_rad;
  j["horizon_s"] = in.horizon_s;
  j["quiet"] = r.time_to_quiet_s.has_value();
  if (r.time_to_quiet_s) j["time_to_quiet_s"] = *r.time_to_quiet_s;
  // Values of an unfinished simulation are absent, never partial.
  const bool completed = r.simulation.integration.completed();
  if (r.residual_vibration_energy_J) j["residual_vibration_energy_J"] = *r.residual_vibration_energy_J;
  if (completed) j["peak_torque_Nm"] = r.peak_torque_Nm;
  if (!r.stiffness_cases.empty()) {
    json cases = json::array();
    for (const SlewStiffnessCase& c : r.stiffness_cases) {
      json e = {{"scaling", c.scaling}, {"completed", c.completed()}, {"termination", ToString(c.termination)}};
      if (c.completed()) {
        e["quiet"] = c.time_to_quiet_s.has_value();
        if (c.time_to_quiet_s) e["time_to_quiet_s"] = *c.time_to_quiet_s;
        if (c.residual_vibration_energy_J) e["residual_vibration_energy_J"] = *c.residual_vibration_energy_J;
        if (c.peak_torque_Nm) e["peak_torque_Nm"] = *c.peak_torque_Nm;
      } else {
        e["message"] = c.message;
      }
      cases.push_back(e);
    }
    j["stiffness_cases"] = cases;
  }
  j["saturated"] = r.simulation.saturated;
  j["damping"] = in.gains_si.has_value();
  if (!r.pointing_error_rad.empty()) j["final_pointing_error_rad"] = r.pointing_error_rad.back();
  const IntegrationResult& traj = r.simulation.integration;
  j["integrator"] = {{"steps", traj.stats.steps}, {"rhs_evaluations", traj.stats.rhs_evaluations}};
  j["wall_time_s"] = r.wall_time_s;
  return j;
}

std::string SlewCsv(const SlewJobResult& r) {
  const IntegrationResult& traj = r.simulation.integration;
  std::ostringstream os;
  os << "t_s,th1_rad,th2_rad,th3_rad,th4_rad,torque_Nm,pointing_error_rad,abs_pointing_error_rad\n";
  for (size_t i = 0; i < traj.t.size(); ++i) {
    os << CsvNumber(traj.t[i]);
    for (int k = 0; k < 4; ++k) os << "," << CsvNumber(traj.x[i][k]);
    // |e| for the log plot: a zero would leave the log scale; 1e-30 rad is none.
    os << "," << CsvNumber(r.simulation.torque_Nm[i]) << "," << CsvNumber(r.pointing_error_rad[i]) << ","
       << CsvNumber(std::max(std::abs(r.pointing_error_rad[i]), 1e-30)) << "\n";
  }
  return os.str();
}

// V(ratio omega_k) of the shaper for each designed mode, ratio 0.7 .. 1.3.
std::string SensitivityCsv(const SlewJobResult& r) {
  std::ostringstream os;
  os << "frequency_ratio";
  for (size_t k = 0; k < r.shaped_modes_rad_s.size(); ++k) os << ",mode_" << k + 1 << "_residual";
  os << "\n";
  for (int i = 0; i <= 60; ++i) {
    const double ratio = 0.7 + 0.01 * i;
    os << CsvNumber(ratio);
    for (double omega : r.shaped_modes_rad_s) os << "," << CsvNumber(ResidualVibration(*r.shaper, ratio * omega));
    os << "\n";
  }
  return os.str();
}

std::vector<PlotSpec> Plots(const SlewJobResult& r) {
  PlotSpec angles{"angles", "Slew: mast and antenna angles", "angle [urad] (th3 [mrad])",
                  {{2, 1e6, "th1"}, {3, 1e6, "th2"}, {4, 1e3, "th3 [mrad]"}, {5, 1e6, "th4"}}};
  PlotSpec torque{"torque", "Slew: motor torque", "torque [Nm]", {{6, 1.0, "u"}}};
  PlotSpec error{"pointing_error", "Slew: dish pointing error |th2 + th3 + th4 - angle|", "error [urad]",
                 {{8, 1e6, "|e|"}}};
  error.log_y = true;
  std::vector<PlotSpec> plots{angles, torque, error};
  if (r.shaper) {
    PlotSpec s{"sensitivity", "Shaper: residual vibration vs the mode's frequency error", "V",
               {}, 1, "omega / omega_design"};
    s.csv = "sensitivity.csv";
    for (size_t k = 0; k < r.shaped_modes_rad_s.size(); ++k)
      s.series.push_back({static_cast<int>(k) + 2, 1.0, "mode " + std::to_string(k + 1)});
    plots.push_back(s);
  }
  return plots;
}

}  // namespace

void ReadShaperKeys(YamlMap& p, SlewJobInput* in) {
  std::vector<std::string> shapers;
  for (const auto& e : kShaperKindNames.entries) shapers.emplace_back(e.second);
  if (p.HasScalar("shaper")) {
    in->shaper = *kShaperKindNames.Parse(p.Choice("shaper", shapers));
  } else {
    for (const std::string& name : p.Choices("shaper", shapers)) in->mode_shapers.push_back(*kShaperKindNames.Parse(name));
    if (!p.Has("modes")) p.Fail("shaper", "a list of shapers needs the list of modes they act on");
  }
  if (p.Has("modes")) {
    for (double v : p.Numbers("modes")) {
      if (v != std::floor(v)) p.Fail("modes", "mode numbers are whole numbers");
      in->shaped_modes.push_back(static_cast<int>(std::clamp(v, -1e6, 1e6)));
    }
  }
  in->ei_tolerance = p.Number("ei_tolerance", in->ei_tolerance);
}

void ReadSlewSection(YamlMap& m, SlewJobInput* input, bool with_profile) {
  SlewJobInput& in = *input;
  in.angle_rad = ReadAngleDeg(m, "angle_deg", 90.0);
  ReadOptions(m, SlewOptionSchema(), static_cast<SlewOptions*>(&in));
  if (!with_profile) m.Reject("profile", "the design finds the profile");
  if (auto p = with_profile ? m.OptionalMap("profile") : std::nullopt) {
    std::vector<std::string> kinds;
    for (const auto& e : kSlewProfileKindNames.entries) kinds.emplace_back(e.second);
    in.profile = *kSlewProfileKindNames.Parse(p->Choice("type", kinds));
    if (in.profile == SlewProfileKind::kCoast) {
      if (p->Has("coast_s")) in.coast_s = p->Number("coast_s");
    } else {
      p->Reject("coast_s", "only a bang_coast_bang profile has a coast");
    }
    if (in.profile == SlewProfileKind::kSymmetricSwitches) {
      if (p->Has("fractions")) in.switch_fractions = p->Numbers("fractions");
      in.angle_trim_rad = 1e-6 * p->Number("angle_trim_urad", 0.0);
      in.middle_shift_s = p->Number("middle_shift_s", 0.0);
    } else {
      for (const char* k : {"fractions", "angle_trim_urad", "middle_shift_s"})
        p->Reject(k, "only a symmetric_switches profile has it");
    }
    if (in.profile == SlewProfileKind::kShaped ||
        (in.profile == SlewProfileKind::kSymmetricSwitches && p->Has("shaper"))) {
      ReadShaperKeys(*p, &in);
    } else {
      for (const char* k : {"shaper", "modes", "ei_tolerance"})
        p->Reject(k, "only a shaped or a symmetric_switches profile with a shaper has it");
    }
    p->RejectUnknownKeys();
  }
  if (auto g = m.OptionalMap("damping")) {
    std::vector<std::string> units;
    for (const auto& entry : kGainUnitNames.entries) units.emplace_back(entry.second);
    in.gain_units = *kGainUnitNames.Parse(g->Choice("units", units));
    in.gains = ReadGains(*g, "values");
    g->RejectUnknownKeys();
  }
  if (m.Has("stiffness_scalings")) in.stiffness_scalings = m.Numbers("stiffness_scalings");
  in.band_rad = 1e-6 * m.Number("band_urad", 1e6 * in.band_rad);
  m.RejectUnknownKeys();
}

void ResolveSlewGains(const AntennaModel& model, SlewJobInput* in, nlohmann::json* summary) {
  if (!in->gains) return;
  Vector8d si;
  std::string error;
  if (!GainsInSi(model, *in->gains, in->gain_units, &si, &error)) throw JobInputError("slew.damping.values", error);
  in->gains_si = si;
  (*summary)["gains"] = {{"units_given", kGainUnitNames.Name(in->gain_units)},
                         {"report_units", VectorJson(si / model.normalization_kgm2())},
                         {"si", VectorJson(si)}};
  (*summary)["controller"] = StateFeedbackJson(si);
}

nlohmann::json SlewSummary(const SlewJobInput& in, const SlewJobResult& r) { return Summary(in, r); }

nlohmann::json SlewProfileKeys(const SlewJobInput& in) {
  json p = {{"type", kSlewProfileKindNames.Name(SlewProfileKind::kSymmetricSwitches)},
            {"fractions", in.switch_fractions},
            {"angle_trim_urad", 1e6 * in.angle_trim_rad},
            {"middle_shift_s", in.middle_shift_s}};
  if (!in.shaped_modes.empty()) {
    bool ei = in.mode_shapers.empty() && in.shaper == ShaperKind::kEi;
    if (in.mode_shapers.empty()) {
      p["shaper"] = kShaperKindNames.Name(in.shaper);
    } else {
      json kinds = json::array();
      for (ShaperKind k : in.mode_shapers) {
        kinds.push_back(kShaperKindNames.Name(k));
        ei = ei || k == ShaperKind::kEi;
      }
      p["shaper"] = kinds;
    }
    p["modes"] = in.shaped_modes;
    if (ei) p["ei_tolerance"] = in.ei_tolerance;
  }
  return p;
}

void SetStiffnessCasesEnding(const SlewJobResult& r, JobOutcome* out) {
  if (!out->success) return;
  if (const SlewStiffnessCase* c = r.FirstIncompleteCase()) {
    out->success = false;
    out->termination = ToString(c->termination);
    char what[80];
    std::snprintf(what, sizeof what, "the stiffness case x%g", c->scaling);
    out->failure = std::string(what) + " ended with " + out->termination + ": " + c->message;
  }
}
std::vector<PlotSpec> SlewPlots(const SlewJobResult& r) { return Plots(r); }
void AddSlewTables(const SlewJobResult& r, JobOutcome* out) {
  out->tables.emplace_back("slew.csv", SlewCsv(r));
  if (r.shaper) out->tables.emplace_back("sensitivity.csv", SensitivityCsv(r));
}

SlewKind::Input SlewKind::Read(YamlMap& top) {
  Input in;
  in.integrator = ReadIntegrator(top);
  YamlMap m = top.Map("slew");
  ReadSlewSection(m, &in, true);
  Validate(in, top);
  return in;
}

JobOutcome SlewKind::Run(const Problem& problem, const Input& input, const RunControl& control) {
  const AntennaModel model = MakeModel(problem, input.angle_rad);
  Input in = input;
  in.integrator.control = &control;
  JobOutcome out;
  ResolveSlewGains(model, &in, &out.summary);
  SlewJobResult r;
  try {
    r = RunSlewJob(model, in);
  } catch (const std::invalid_argument& e) {
    // The job's messages start with their key ("slew.horizon_s: ...").
    const std::string what = e.what();
    const size_t colon = what.find(": ");
    if (what.rfind("slew.", 0) == 0 && colon != std::string::npos)
      throw JobInputError(what.substr(0, colon), what.substr(colon + 2));
    throw JobInputError("slew", what);
  }
  out.summary.update(Summary(in, r));
  out.summary["resolved_options"] = {{"slew", OptionsJson(SlewOptionSchema(), static_cast<const SlewOptions&>(in))},
                                     {"integrator", OptionsJson(IntegratorOptionSchema(), in.integrator)}};
  AddSlewTables(r, &out);
  out.plot_csv = "slew.csv";
  out.plots = Plots(r);
  SetIntegrationEnding(r.simulation.integration, "the slew simulation", &out);
  SetStiffnessCasesEnding(r, &out);
  return out;
}

}  // namespace antenna
