#include "kinds/slew_design_kind.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "io/json_format.h"
#include "kinds/option_reading.h"
#include "kinds/problem.h"
#include "kinds/problem_reading.h"
#include "kinds/kind_support.h"
#include "kinds/slew_kind.h"

namespace antenna {

using nlohmann::json;

SlewDesignKind::Input SlewDesignKind::Read(YamlMap& top) {
  Input in;
  in.slew.integrator = ReadIntegrator(top);
  YamlMap m = top.Map("slew");
  ReadSlewSection(m, &in.slew, false);
  if (auto d = top.OptionalMap("design")) {
    SlewDesignOptions& o = in.design;
    ReadOptions(*d, SlewDesignOptionSchema(), &o);
    o.seed = d->Seed("seed", o.seed);
    if (d->Has("stiffness_scalings")) o.stiffness_scalings = d->Numbers("stiffness_scalings");
    o.robust_correction = d->Boolean("robust_correction", o.robust_correction);
    if (d->Has("damping_candidates")) {
      std::vector<std::string> units;
      for (const auto& entry : kGainUnitNames.entries) units.emplace_back(entry.second);
      std::vector<YamlMap> candidates = d->MapList("damping_candidates");
      if (candidates.empty()) {
        d->Fail("damping_candidates", "an empty list; give at least one candidate, or leave the key out (then slew.damping, if any)");
      }
      for (YamlMap& c : candidates) {
        SlewDampingCandidate cand;
        cand.name = c.String("name");
        cand.units = *kGainUnitNames.Parse(c.Choice("units", units));
        cand.gains = ReadGains(c, "values");
        c.RejectUnknownKeys();
        in.damping_candidates.push_back(cand);
      }
    }
    // The profile may be shaped on listed modes (slew.profile's shaper keys).
    if (d->Has("shaper")) {
      ReadShaperKeys(*d, &in.slew);
    } else {
      for (const char* k : {"modes", "ei_tolerance"}) d->Reject(k, "only with a shaper");
    }
    if (auto i = d->OptionalMap("integrator")) {
      o.integrator.relative_tolerance = i->Number("rtol", o.integrator.relative_tolerance);
      o.integrator.absolute_tolerance = i->Number("atol", o.integrator.absolute_tolerance);
      i->RejectUnknownKeys();
    }
    d->RejectUnknownKeys();
  }
  // The shaper keys are read from design: (design.modes, design.shaper,
  // design.ei_tolerance) into the slew's profile: an error names them there.
  std::string error;
  if (!in.IsValid(&error)) {
    if (error.rfind("slew.profile.", 0) == 0 && top.Has("design")) error = "design." + error.substr(13);
    top.FailValidation(error);
  }
  return in;
}

JobOutcome SlewDesignKind::Run(const Problem& problem, const Input& input, const RunControl& control) {
  const AntennaModel model = MakeModel(problem, input.slew.angle_rad);
  Input in = input;
  in.slew.integrator.control = &control;
  in.design.control = &control;
  JobOutcome out;
  ResolveSlewGains(model, &in.slew, &out.summary);
  for (size_t i = 0; i < in.damping_candidates.size(); ++i) {
    SlewDampingCandidate& c = in.damping_candidates[i];
    std::string error;
    if (!GainsInSi(model, c.gains, c.units, &c.gains_si, &error))
      throw JobInputError("design.damping_candidates[" + std::to_string(i) + "].values", error);
  }
  SlewDesignJobResult r;
  try {
    r = RunSlewDesignJob(model, in);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const size_t colon = what.find(": ");
    if ((what.rfind("slew.", 0) == 0 || what.rfind("design.", 0) == 0) && colon != std::string::npos)
      throw JobInputError(what.substr(0, colon), what.substr(colon + 2));
    throw JobInputError("design", what);
  }
  json starts = json::array();
  for (const SlewDesignStart& s : r.design.starts) {
    json j = {{"initial_fractions", s.initial_fractions},
              {"fractions", s.fractions},
              {"angle_trim_rad", s.angle_trim_rad},
              {"middle_shift_s", s.middle_shift_s},
              {"slew_end_s", s.slew_end_s},
              {"max_pointing_error_after_slew_rad", s.max_pointing_error_rad},
              {"max_error_after_slew_s", s.max_error_after_slew_s},
              {"evaluations", s.evaluations},
              {"termination", kSlewDesignTerminationNames.Name(s.termination)},
              {"wall_time_s", s.wall_time_s}};
    if (s.within_bound_after_s >= 0.0) {
      j["within_bound_after_s"] = s.within_bound_after_s;
    } else {
      j["within_bound_at_window_end"] = false;
    }
    if (!s.message.empty()) j["message"] = s.message;
    starts.push_back(j);
  }
  json design = {{"switches", in.design.switches},
                 {"window_s", in.design.window_s},
                 {"window_delay_s", in.design.window_delay_s},
                 {"margin", in.design.margin},
                 {"stiffness_scalings", in.design.stiffness_scalings},
                 {"robust_correction", in.design.robust_correction},
                 {"starts", starts},
                 {"best_start", r.design.best_start},
                 {"verified_start", r.verified_start},
                 {"converged", r.converged},
                 {"evaluations", r.design.evaluations},
                 {"design_wall_time_s", r.design.wall_time_s}};
  if (!r.damping_choices.empty()) {
    json choices = json::array();
    for (const SlewDampingChoice& c : r.damping_choices) {
      json j = {{"name", c.name}, {"quiet", c.time_to_quiet_s.has_value()}};
      if (c.time_to_quiet_s) j["time_to_quiet_s"] = *c.time_to_quiet_s;
      if (c.worst_time_to_quiet_s) j["worst_time_to_quiet_s"] = *c.worst_time_to_quiet_s;
      choices.push_back(j);
    }
    design["damping_choices"] = choices;
  }
  if (r.chosen_damping >= 0 && !r.incomplete_candidate) {
    design["chosen_damping"] = r.damping_choices[r.chosen_damping].name;
    const SlewDampingCandidate& chosen = in.damping_candidates[r.chosen_damping];
    out.summary["gains"] = {{"units_given", kGainUnitNames.Name(chosen.units)},
                            {"report_units", VectorJson(chosen.gains_si / model.normalization_kgm2())},
                            {"si", VectorJson(chosen.gains_si)}};
    out.summary["controller"] = StateFeedbackJson(chosen.gains_si);
  }
  out.summary["design"] = design;
  out.summary["resolved_options"]["slew"] = OptionsJson(SlewOptionSchema(), static_cast<const SlewOptions&>(in.slew));
  out.summary["resolved_options"]["design"] = OptionsJson(SlewDesignOptionSchema(), in.design);
  out.summary["resolved_options"]["design"]["seed"] = in.design.seed;
  // The search's runs take design.integrator's rtol and atol (its only
  // keys); the verification takes integrator: (resolved_options.integrator).
  static const std::vector<std::string> kDesignIntegratorKeys = {"rtol", "atol"};
  out.summary["resolved_options"]["design"]["integrator"] =
      OptionsJson(IntegratorOptionSchema(), in.design.integrator, &kDesignIntegratorKeys);
  out.summary["resolved_options"]["integrator"] = OptionsJson(IntegratorOptionSchema(), in.slew.integrator);
  char why[240];
  std::snprintf(why, sizeof why, "no start found a slew after which the dish stays within %.3g urad for %.3g s",
                in.design.margin * in.slew.band_rad * 1e6, in.design.window_s);
  if (in.design.window_delay_s > 0.0) {
    std::snprintf(why + std::strlen(why), sizeof why - std::strlen(why), " from %.3g s after it",
                  in.design.window_delay_s);
  }
  // Starts stopped by the time limit, none converged: the limit, not
  // infeasibility, ended the job.
  bool timed_out = false;
  for (const SlewDesignStart& s : r.design.starts) timed_out = timed_out || s.termination == SlewDesignTermination::kTimeLimit;
  if (!r.converged && (timed_out || control.TimeUp())) {
    out.success = false;
    out.termination = "time_limit";
    out.failure = "the time limit was reached before a start met the design constraint";
    if (!r.verification) return out;
  }
  if (!r.verification) {
    out.success = false;
    out.termination = kSlewDesignJobTerminationNames.Name(SlewDesignJobTermination::kInfeasible);
    out.failure = why;
    return out;
  }
  out.summary.update(SlewSummary(*r.best_input, *r.verification));
  // The verified profile as `slew.profile:` keys: a `kind: slew` problem
  // with this slew's keys and these evaluates it without designing.
  out.summary["design"]["profile_as_slew_job"] = SlewProfileKeys(*r.best_input);
  AddSlewTables(*r.verification, &out);
  out.plot_csv = "slew.csv";
  out.plots = SlewPlots(*r.verification);
  if (out.success) SetIntegrationEnding(r.verification->simulation.integration, "the verification simulation", &out);
  if (out.success && r.incomplete_candidate) {
    out.success = false;
    out.termination = ToString(*r.incomplete_candidate);
    out.failure = r.incomplete_message + " (no damping chosen)";
  }
  SetStiffnessCasesEnding(*r.verification, &out);
  if (out.success && !r.converged) {
    const SlewDesignStart& v = r.design.starts[r.verified_start];
    out.success = false;
    out.termination = kSlewDesignJobTerminationNames.Name(SlewDesignJobTermination::kInfeasible);
    // Which constraint binds and by how much, and the window the profile
    // does reach (design.window_delay_s from which it would be met).
    const double bound = in.design.margin * in.slew.band_rad;
    char more[320];
    std::snprintf(more, sizeof more, " (least: %.3g urad at %.3g s after the slew, %.3g urad above the bound; ",
                  v.max_pointing_error_rad * 1e6, v.max_error_after_slew_s, (v.max_pointing_error_rad - bound) * 1e6);
    std::string reached = more;
    if (v.within_bound_after_s >= 0.0) {
      std::snprintf(more, sizeof more, "within it from %.4g s after the slew on, so design.window_delay_s: %.4g is met; ",
                    v.within_bound_after_s, v.within_bound_after_s);
    } else {
      std::snprintf(more, sizeof more, "still outside it at the window's end; ");
    }
    reached += more;
    std::snprintf(more, sizeof more, "start %d, verified and written)", r.verified_start);
    out.failure = std::string(why) + reached + more;
    out.summary["design"]["binding"] = {
        {"constraint", "window"},
        {"bound_rad", bound},
        {"max_pointing_error_rad", v.max_pointing_error_rad},
        {"excess_rad", v.max_pointing_error_rad - bound},
        {"at_s_after_slew", v.max_error_after_slew_s}};
    if (v.within_bound_after_s >= 0.0) out.summary["design"]["binding"]["within_bound_after_s"] = v.within_bound_after_s;
  }
  if (out.success && !r.verification->time_to_quiet_s) {
    out.success = false;
    out.termination = kSlewDesignJobTerminationNames.Name(SlewDesignJobTermination::kNotQuiet);
    out.failure = "the designed slew does not reach quiet within the horizon";
  }
  return out;
}

}  // namespace antenna
