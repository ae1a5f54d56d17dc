#include "kinds/design_kind.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "design/controller_registry.h"
#include "design/formulation_registry.h"
#include "io/json_format.h"
#include "kinds/problem.h"
#include "kinds/option_reading.h"
#include "kinds/problem_reading.h"
#include "kinds/kind_support.h"
#include "kinds/montecarlo_kind.h"

namespace antenna {
namespace {

using nlohmann::json;

// Which design methods read each key of `design:` (method and
// pitch_angle_deg are read by all). A key of another method is an error,
// never silently applied. The optimization methods' keys are those of the
// solver and the starts, and those their objective and its blocks declare
// (FormulationKeys).
struct KeyUse {
  std::string key;
  std::vector<std::string> methods;
};
std::vector<KeyUse> MakeDesignKeys() {
  std::vector<KeyUse> keys = {
      {"modes", {"eigop"}},
      {"damping_ratio", {"eigop"}},
      {"target_frequencies", {"eigop"}},
      {"homotopy_steps", {"eigop"}},
      {"max_inner_iterations", {"eigop"}},
      {"tolerance", {"eigop"}},
      {"weights", {"eigop"}},
      {"initial_gains", {"eigop"}},
  };
  const auto use = [&keys](const std::string& key, const std::string& method) {
    auto it = std::find_if(keys.begin(), keys.end(), [&](const KeyUse& u) { return u.key == key; });
    if (it == keys.end()) it = keys.insert(keys.end(), KeyUse{key, {}});
    it->methods.push_back(method);
  };
  for (const std::string& method : ObjectiveNames()) {
    for (const char* key : {"initial_gains", "eigop_start", "solver", "solver_tolerance", "max_evaluations",
                            "max_restarts", "polish_steps", "max_time_s", "kkt", "starts", "seed", "threads", "controller",
                            "measurement_filter_rad_s"}) {
      use(key, method);
    }
    for (const std::string& key : FormulationKeys(ObjectiveNamed(method))) use(key, method);
  }
  return keys;
}
const std::vector<KeyUse>& DesignKeys() {
  static const std::vector<KeyUse> keys = MakeDesignKeys();
  return keys;
}

// A key of `design:` that `method` does not read is an error: a key of
// another method names the methods that read it; a key of a constraint block
// that the formulation does not have names that block (added by
// design.constraints). `extra`: the blocks added by design.constraints; a
// key of a controller structure other than `structure` (design.controller)
// names its structure.
void RejectKeysOfOtherMethods(const YamlMap& m, const std::string& method, const std::vector<std::string>& extra,
                              const std::string& structure) {
  const DesignObjective* objective = FindObjective(method);
  const std::vector<std::string> formulation =
      objective ? FormulationKeys(*objective, extra) : std::vector<std::string>{};
  // The table has each method's keys without added blocks; the added
  // blocks' keys come from FormulationKeys.
  const auto reads = [&](const KeyUse& use) {
    return std::find(use.methods.begin(), use.methods.end(), method) != use.methods.end() ||
           std::find(formulation.begin(), formulation.end(), use.key) != formulation.end();
  };
  for (const KeyUse& use : DesignKeys()) {
    if (!m.Has(use.key) || reads(use)) continue;
    std::string list;
    for (const std::string& other : use.methods) list += (list.empty() ? "" : ", ") + other;
    m.Fail(use.key, "not used by method " + method + " (a key of: " + list + ")");
  }
  for (const std::string& name : ConstraintBlockNames()) {
    for (const std::string& key : ConstraintBlockNamed(name).keys()) {
      if (!m.Has(key) || std::find(formulation.begin(), formulation.end(), key) != formulation.end()) continue;
      if (std::any_of(DesignKeys().begin(), DesignKeys().end(), [&](const KeyUse& u) { return u.key == key; })) continue;
      m.Fail(key, objective ? "not used by method " + method + " (a key of the " + name +
                                  " constraint block: add it with design.constraints: [" + name + "])"
                            : "not used by method " + method + " (a key of the " + name +
                                  " constraint block of the optimization methods)");
    }
  }
  const std::vector<std::string> own = objective ? ControllerStructureKeys(structure) : std::vector<std::string>{};
  for (const std::string& name : ControllerStructureNames()) {
    for (const std::string& key : ControllerStructureKeys(name)) {
      if (!m.Has(key) || std::find(own.begin(), own.end(), key) != own.end()) continue;
      m.Fail(key, objective ? "a key of controller structure " + name + " (set design.controller: " + name + ")"
                            : "not used by method " + method + " (a key of controller structure " + name + ")");
    }
  }
}

// The EIGOP keys, in `design:` (method eigop) or `design.eigop_start:`.
void ReadEigop(YamlMap& m, EigopOptions* e) {
  if (m.Has("modes")) {
    e->modes.clear();
    for (double v : m.Numbers("modes")) {
      if (v != std::floor(v) || v < 1 || v > 4) m.Fail("modes", "modes are numbered 1 to 4");
      e->modes.push_back(static_cast<int>(v) - 1);
    }
  }
  e->damping_ratios.assign(e->modes.size(), m.Number("damping_ratio", 0.1));
  e->target_frequencies = m.Boolean("target_frequencies", e->target_frequencies);
  e->homotopy_steps = m.Integer("homotopy_steps", e->homotopy_steps);
  e->max_inner_iterations = m.Integer("max_inner_iterations", e->max_inner_iterations);
  e->tolerance = m.Number("tolerance", e->tolerance);
  if (m.Has("weights")) e->weights = ReadGains(m, "weights");
  if (m.Has("initial_gains")) e->initial_gains = ReadGains(m, "initial_gains");
}

// A verification run. One cut short (the time limit, a failed step) says
// how far it got and gives no values: a peak or an energy of part of the
// run is not the run's.
json Verification(const ResponseJobResult& r) {
  const IntegrationResult& run = r.simulation.integration;
  json j = {{"termination", ToString(run.termination)}};
  if (!run.completed()) {
    if (!run.t.empty()) j["reached_s"] = run.t.back();
    return j;
  }
  j["peak_torque_Nm"] = r.peak_torque_Nm;
  j["peak_dish_angle_rad"] = r.peak_dish_angle_rad;
  j["saturated"] = r.saturated;
  if (!r.simulation.energy_J.empty()) j["final_energy_J"] = r.simulation.energy_J.back();
  if (r.settling_time_s >= 0) j["settling_time_s"] = r.settling_time_s;
  return j;
}

json ValuesJson(const std::vector<std::string>& keys, const std::vector<double>& values) {
  json j = json::object();
  for (size_t i = 0; i < values.size() && i < keys.size(); ++i) j[keys[i]] = values[i];
  return j;
}

json EvaluationJson(const MemberEvaluation& e) {
  json j;
  j["evaluated"] = e.evaluated;
  if (!e.evaluated) {
    j["message"] = e.message;
    return j;
  }
  j["stable"] = e.closed_loop.stable;
  j["slowest_decay_rate_per_s"] = e.closed_loop.slowest_decay_rate_per_s;
  j["least_damping_ratio"] = e.least_damping_ratio;
  if (std::isfinite(e.peak_torque_Nm)) {
    j["peak_torque_Nm"] = e.peak_torque_Nm;
  } else {
    j["peak_torque_unbounded"] = true;
  }
  j["shortfall"] = e.shortfall;
  return j;
}

json RobustJson(const DesignJobResult& r) {
  const RobustDesignResult& rr = *r.robust;
  json j;
  j["member_state"] = kMemberStateSourceNames.Name(rr.member_state);
  j["objective"] = kRobustObjectiveNames.Name(rr.objective);
  j["worst_case_objective"] = r.objective;
  json members = json::array();
  for (const RobustMember& m : rr.members) {
    json row = {{"origin", m.origin}, {"variant", ToString(m.variant)}, {"weight", m.weight}};
    if (!m.values.empty()) row["parameters"] = ValuesJson(rr.uncertain_keys, m.values);
    row["at_design"] = EvaluationJson(m.at_design);
    row["initial_state"] = m.at_design.initial_deviation;
    if (m.margins.closed_loop_stable) row["loop_margins"] = LoopMarginsJson(m.margins);
    members.push_back(row);
  }
  j["members"] = members;
  json steps = json::array();
  for (const RefinementStep& st : rr.refinement) {
    steps.push_back({{"iteration", st.iteration},
                     {"members", st.members},
                     {"objective", st.objective},
                     {"termination", st.termination},
                     {"candidates", st.candidates},
                     {"worst_shortfall", st.worst_shortfall},
                     {"worst_parameters", ValuesJson(rr.uncertain_keys, st.worst_values)},
                     {"added", st.added},
                     {"added_members", st.added_members},
                     {"wall_time_s", st.wall_time_s}});
  }
  j["refinement"] = {{"converged", rr.refinement_converged}, {"steps", steps}};
  if (rr.check) {
    const DenseCheck& c = *rr.check;
    const auto percentiles = [](const Percentiles& p) {
      return json{{"min", p.min}, {"p1", p.p1}, {"p5", p.p5}, {"p50", p.p50}, {"p95", p.p95}, {"p99", p.p99},
                  {"max", p.max}};
    };
    json check = {{"samples", c.samples},
                  {"evaluated", c.evaluated},
                  {"stable", c.stable},
                  {"stable_fraction", c.stable_fraction},
                  {"stable_fraction_ci95", {c.stable_fraction_lo, c.stable_fraction_hi}},
                  {"within_torque", c.within_torque},
                  {"within_torque_fraction", c.within_torque_fraction},
                  {"max_shortfall", c.max_shortfall},
                  {"wall_time_s", c.wall_time_s}};
    if (c.evaluated > 0) {
      check["slowest_decay_rate_per_s"] = percentiles(c.decay);
      check["least_damping_ratio"] = percentiles(c.damping);
      check["peak_torque_Nm"] = percentiles(c.peak_torque);
      const DenseCheckMember& wd = c.members[static_cast<size_t>(c.worst_decay_member)];
      const DenseCheckMember& wp = c.members[static_cast<size_t>(c.worst_peak_member)];
      check["worst_decay_member"] = {{"member", c.worst_decay_member},
                                     {"parameters", ValuesJson(rr.uncertain_keys, wd.values)},
                                     {"slowest_decay_rate_per_s", wd.slowest_decay_rate_per_s}};
      check["worst_peak_member"] = {{"member", c.worst_peak_member},
                                    {"parameters", ValuesJson(rr.uncertain_keys, wp.values)},
                                    {"peak_torque_Nm", wp.peak_torque_Nm}};
    }
    j["check"] = check;
  }
  return j;
}

// The design set at the design, one row per member.
std::string RobustMembersCsv(const RobustDesignResult& rr) {
  std::ostringstream os;
  os << "member,origin,variant,weight";
  for (const std::string& k : rr.uncertain_keys) os << "," << k;
  os << ",stable,slowest_decay_rate_per_s,least_damping_ratio,peak_torque_Nm,shortfall,gain_margin,phase_margin_deg,"
        "delay_margin_s,disk_alpha\n";
  const auto cell = [](double v) { return std::isfinite(v) ? CsvNumber(v) : std::string(); };
  for (size_t i = 0; i < rr.members.size(); ++i) {
    const RobustMember& m = rr.members[i];
    os << i << "," << m.origin << "," << ToString(m.variant) << "," << CsvNumber(m.weight);
    for (size_t k = 0; k < rr.uncertain_keys.size(); ++k) os << "," << (k < m.values.size() ? CsvNumber(m.values[k]) : "");
    const MemberEvaluation& e = m.at_design;
    if (e.evaluated) {
      os << "," << (e.closed_loop.stable ? 1 : 0) << "," << cell(e.closed_loop.slowest_decay_rate_per_s) << ","
         << cell(e.least_damping_ratio) << "," << cell(e.peak_torque_Nm) << "," << cell(e.shortfall);
    } else {
      os << ",,,,,";
    }
    const LoopMargins& g = m.margins;
    if (g.closed_loop_stable) {
      os << "," << cell(g.gain_margin) << "," << cell(g.phase_margin_deg) << "," << cell(g.delay_margin_s) << ","
         << cell(g.disk_alpha) << "\n";
    } else {
      os << ",,,,\n";
    }
  }
  return os.str();
}

// Every member of the dense check (its parameters, so that any one can be
// run alone).
std::string CheckCsv(const RobustDesignResult& rr) {
  std::ostringstream os;
  os << "member";
  for (const std::string& k : rr.uncertain_keys) os << "," << k;
  os << ",stable,slowest_decay_rate_per_s,least_damping_ratio,peak_torque_Nm,shortfall\n";
  const DenseCheck& c = *rr.check;
  for (size_t i = 0; i < c.members.size(); ++i) {
    const DenseCheckMember& m = c.members[i];
    os << i;
    for (double v : m.values) os << "," << CsvNumber(v);
    if (m.evaluated) {
      os << "," << (m.stable ? 1 : 0) << "," << CsvNumber(m.slowest_decay_rate_per_s) << ","
         << CsvNumber(m.least_damping_ratio) << "," << CsvNumber(m.peak_torque_Nm) << "," << CsvNumber(m.shortfall)
         << "\n";
    } else {
      os << ",,,,,\n";
    }
  }
  return os.str();
}

// Histograms of the check's slowest decay and peak torque, 50 bins each.
std::string CheckHistogramCsv(const DenseCheck& c) {
  constexpr int kBins = 50;
  const auto histogram = [&](auto value, double lo, double hi) {
    std::vector<std::int64_t> count(kBins, 0);
    const double width = hi > lo ? (hi - lo) / kBins : 1.0;
    for (const DenseCheckMember& m : c.members) {
      if (!m.evaluated) continue;
      ++count[std::clamp(static_cast<int>((value(m) - lo) / width), 0, kBins - 1)];
    }
    return std::pair{count, width};
  };
  const auto [decay, dw] = histogram([](const DenseCheckMember& m) { return m.slowest_decay_rate_per_s; },
                                     c.decay.min, c.decay.max);
  const auto [peak, pw] =
      histogram([](const DenseCheckMember& m) { return m.peak_torque_Nm; }, c.peak_torque.min, c.peak_torque.max);
  std::ostringstream os;
  os << "bin,slowest_decay_rate_per_s,members_by_decay,peak_torque_Nm,members_by_peak\n";
  for (int b = 0; b < kBins; ++b) {
    os << b << "," << CsvNumber(c.decay.min + (b + 0.5) * dw) << "," << decay[b] << ","
       << CsvNumber(c.peak_torque.min + (b + 0.5) * pw) << "," << peak[b] << "\n";
  }
  return os.str();
}

json Summary(const DesignJobResult& r) {
  json j;
  j["variant"] = ToString(r.variant);
  j["method"] = r.method;
  j["solver"] = r.solver;
  j["message"] = r.message;
  j["iterations"] = r.iterations;
  j["evaluations"] = r.evaluations;
  j["design_wall_time_s"] = r.design_wall_time_s;
  if (!r.solver_termination.empty()) j["solver_termination"] = r.solver_termination;
  if (!r.starts.empty()) {
    json starts = json::array();
    for (const DesignStart& st : r.starts) {
      json row = {{"origin", st.origin},
                  {"termination", ToString(st.termination)},
                  {"solver_termination", st.solver_termination},
                  {"iterations", st.iterations},
                  {"restarts", st.restarts},
                  {"polish_steps", st.polish_steps},
                  {"polish_accepted", st.polish_accepted},
                  {"evaluations", st.evaluations},
                  {"wall_time_s", st.wall_time_s},
                  {"initial_gains", VectorJson(st.initial_gains)}};
      if (st.gains.allFinite()) row["gains"] = VectorJson(st.gains);
      if (st.kkt.evaluated) {
        row["kkt"] = {{"satisfied", st.kkt.satisfied},
                      {"stationarity", st.kkt.stationarity},
                      {"max_violation", st.kkt.max_violation},
                      {"largest_row", st.kkt.largest_row},
                      {"active_rows", st.kkt.active_rows},
                      {"largest_rows", st.kkt.largest_rows},
                      {"active_bounds", st.kkt.active_bounds},
                      {"largest_multiplier", st.kkt.largest_multiplier},
                      {"slack_lag", st.slack_lag}};
      }
      if (!st.message.empty()) row["message"] = st.message;
      // A start that ended at an unstable closed loop has an unbounded
      // torque: its objective or violation is absent, never a number.
      if (std::isfinite(st.objective_at_start)) row["objective_at_start"] = st.objective_at_start;
      if (std::isfinite(st.objective)) row["objective"] = st.objective;
      if (std::isfinite(st.constraint_violation)) row["constraint_violation"] = st.constraint_violation;
      if (!st.started) {
        row["started"] = false;
      } else if (!std::isfinite(st.objective) || !std::isfinite(st.constraint_violation)) {
        row["unbounded"] = true;
      }
      starts.push_back(row);
    }
    j["starts"] = starts;
    j["best_start"] = r.best_start;
    if (r.has_gains) {
      // The converged starts that reached the design's objective (to 1e-6
      // of it): one alone says the answer hangs on that start's path and
      // moves with rounding (design/gain-design.md, "Rounding"); 0 when no
      // start converged (the design is then the best feasible point).
      int reached = 0;
      for (const DesignStart& st : r.starts) {
        if (st.termination == DesignTermination::kConverged &&
            std::abs(st.objective - r.objective) <= 1e-6 * std::abs(r.objective)) {
          ++reached;
        }
      }
      j["best_reached_by_starts"] = reached;
      j["objective"] = r.objective;
      j["objective_at_start"] = r.objective_at_start;
      j["objective_unit"] = ObjectiveNamed(r.method).unit();
    }
  }
  if (!r.has_gains) return j;  // no design: nothing else to say
  j["gains"]["report_units"] = VectorJson(r.gains_report);
  j["gains"]["si"] = VectorJson(r.gains_si);
  if (r.controller.num_states() > 0) {
    // Not a state feedback to paste elsewhere: the gains act on the
    // filtered measurements; the controller is `controller`.
    j["gains"]["meaning"] =
        "the parameters of a controller with states (its gains on the filtered measurements, its DC gains); "
        "u = -g^T z is not this controller: use `controller`";
  }
  j["controller"] = ControllerJson(r.controller_structure, r.controller);
  // The post-maneuver state (th3 - alpha) the design and its verification start from.
  j["post_maneuver_state"] = StateJson(r.initial_deviation);
  json eig = json::array();
  for (const auto& l : r.closed_loop.eigenvalues) eig.push_back(ComplexJson(l));
  j["closed_loop"]["eigenvalues"] = eig;
  j["closed_loop"]["damping_ratios"] = r.closed_loop.damping_ratios;
  j["closed_loop"]["omega_rad_s"] = r.closed_loop.omega_rad_s;
  j["closed_loop"]["slowest_decay_rate_per_s"] = r.closed_loop.slowest_decay_rate_per_s;
  j["closed_loop"]["stable"] = r.closed_loop.stable;
  // An unstable design has an unbounded torque: no number, a flag. NaN:
  // not known (EIGOP's violation is its linear verification's, which did
  // not finish).
  if (std::isfinite(r.constraint_violation)) {
    j["constraint_violation"] = r.constraint_violation;
  } else if (!std::isnan(r.constraint_violation)) {
    j["constraint_violation_unbounded"] = true;
  }
  if (r.verified) {
    if (r.linear.simulation.integration.completed()) {
      j["peak_torque_Nm"] = r.linear.peak_torque_Nm;
      if (r.linear.settling_time_s >= 0) j["settling_time_s"] = r.linear.settling_time_s;
    }
    j["verification"]["linear"] = Verification(r.linear);
    j["verification"]["nonlinear_clipped"] = Verification(r.nonlinear);
  }
  if (r.margins) j["loop_margins"] = LoopMarginsJson(*r.margins);
  if (r.robust) j["robust"] = RobustJson(r);
  if (r.method == "eigop") {
    json steps = json::array();
    for (const EigopStep& s : r.eigop.history) {
      steps.push_back({{"alpha", s.alpha}, {"iterations", s.iterations}, {"error", s.error},
                       {"gains", VectorJson(s.gains)}});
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
  if (!r.verified) return os.str();
  const auto& a = r.linear;
  const auto& b = r.nonlinear;
  const size_t n = std::min(a.dish_angle_rad.size(), b.dish_angle_rad.size());
  for (size_t i = 0; i < n; ++i) {
    os << CsvNumber(a.simulation.integration.t[i]) << "," << CsvNumber(a.dish_angle_rad[i]) << ","
       << CsvNumber(a.simulation.torque_Nm[i]) << "," << CsvNumber(a.simulation.energy_J[i]) << ","
       << CsvNumber(b.dish_angle_rad[i]) << "," << CsvNumber(b.simulation.torque_Nm[i]) << ","
       << CsvNumber(b.simulation.energy_J[i]) << "\n";
  }
  return os.str();
}

std::vector<PlotSpec> Plots() {
  const double urad = 1e6;
  // Columns of DesignCsv: 1 t, 2 dish (linear), 3 torque, 4 energy,
  // 5 dish (nonlinear, clipped), 6 torque, 7 energy.
  return {
      {"dish_angle", "closed-loop dish vibration, linear and nonlinear (clipped)", "angle [urad]",
       {{2, urad, "linear"}, {5, urad, "nonlinear, clipped", true}}},
      {"torque", "gimbal motor torque", "torque [Nm]", {{3, 1.0, "linear"}, {6, 1.0, "nonlinear, clipped", true}}},
      {"energy", "total energy T + V", "energy [J]", {{4, 1.0, "linear"}, {7, 1.0, "nonlinear, clipped", true}}},
  };
}


// `models:`, `uncertainty:` and `robust:` of a robust design.
RobustDesignOptions ReadRobust(YamlMap& top) {
  RobustDesignOptions o;
  if (top.Has("models")) {
    std::vector<YamlMap> list = top.MapList("models");
    if (list.empty()) top.Fail("models", "the model set is empty: give at least one model or leave the key out");
    int i = 0;
    for (YamlMap& m : list) {
      ModelSetEntry e;
      e.name = m.String("name", "model " + std::to_string(i++));
      if (e.name.size() > 200) m.Fail("name", "longer than 200 characters");
      if (m.Has("variant")) {
        e.variant = m.Choice("variant", {"report-1992", "consistent"}) == "report-1992" ? ModelVariant::kReport1992
                                                                                       : ModelVariant::kConsistent;
      }
      e.weight = m.Number("weight", e.weight);
      if (std::optional<YamlMap> model = m.OptionalMap("model")) {
        for (const char* section : {"mast", "antenna", "gimbal"}) {
          std::optional<YamlMap> sec = model->OptionalMap(section);
          if (!sec) continue;
          for (const ModelParameterField& field : ModelParameterFields()) {
            const std::string key = field.key;
            if (key.rfind(std::string(section) + ".", 0) != 0) continue;
            const std::string name = key.substr(std::string(section).size() + 1);
            if (sec->Has(name)) e.values.emplace_back(key, sec->Number(name));
          }
          sec->RejectUnknownKeys();
        }
        model->RejectUnknownKeys();
      }
      m.RejectUnknownKeys();
      o.models.push_back(std::move(e));
    }
  }
  if (top.Has("uncertainty")) {
    o.uncertainty = ReadUncertainty(top);
  } else {  // no box to search or check: those defaults step aside (given values are validated)
    o.refinement_iterations = 0;
    o.check_samples = 0;
  }
  if (std::optional<YamlMap> r = top.OptionalMap("robust")) {
    std::vector<std::string> objectives;
    for (const auto& entry : kRobustObjectiveNames.entries) objectives.emplace_back(entry.second);
    o.objective = *kRobustObjectiveNames.Parse(r->Choice("objective", objectives, kRobustObjectiveNames.Name(o.objective)));
    ReadOptions(*r, RobustOptionSchema(), &o);
    o.include_nominal = r->Boolean("include_nominal", o.include_nominal);
    std::vector<std::string> states;
    for (const auto& entry : kMemberStateSourceNames.entries) states.emplace_back(entry.second);
    o.member_state = *kMemberStateSourceNames.Parse(
        r->Choice("member_state", states, kMemberStateSourceNames.Name(o.member_state)));
    if (std::optional<YamlMap> f = r->OptionalMap("refinement")) {
      ReadOptions(*f, RobustRefinementSchema(), &o);
      f->RejectUnknownKeys();
    }
    if (std::optional<YamlMap> c = r->OptionalMap("check")) {
      o.check_samples = c->Integer("samples", static_cast<int>(o.check_samples));
      o.check_seed = c->Seed("seed", static_cast<std::uint32_t>(o.check_seed));
      c->RejectUnknownKeys();
    }
    r->RejectUnknownKeys();
  }
  return o;
}

// The scalar options the job ran with, defaults included, from the same
// schemas that read and checked them: design (the method's own keys only),
// verification.
json ResolvedOptionsJson(const DesignKind::Input& in) {
  json design = json::object();
  if (in.method != "eigop") {
    design = OptionsJson(SolverOptionSchema(), in.solver);
    design["solver"] = in.solver.algorithm;
    design["kkt"] = OptionsJson(KktOptionSchema(), in.solver.kkt);
    const std::vector<std::string> keys = FormulationKeys(ObjectiveNamed(in.method), in.formulation.constraints);
    design.update(OptionsJson(FormulationOptionSchema(), in.formulation, &keys));
    design.update(OptionsJson(DesignStartsSchema(), in));
    design["seed"] = in.seed;
    const ControllerOptions& c = in.formulation.controller;
    design["controller"] = c.structure;
    if (!c.measured_states.empty()) design["measured_states"] = c.measured_states;
    design["measurement_filter_rad_s"] = c.measurement_filter_rad_s;
    design["torque_constraint"] = kTorqueConstraintNames.Name(in.formulation.torque_constraint);
    if (std::isfinite(in.formulation.max_natural_frequency_rad_s)) {
      design["max_natural_frequency_rad_s"] = in.formulation.max_natural_frequency_rad_s;
    }
  }
  json out = {{"design", design},
              {"verification", OptionsJson(DesignVerificationSchema(), in.verification)},
              {"integrator", OptionsJson(IntegratorOptionSchema(), in.verification.integrator)}};
  out["integrator"]["method"] = ToString(in.verification.integrator.method);
  if (in.robust) {
    out["robust"] = OptionsJson(RobustOptionSchema(), *in.robust);
    out["robust"]["refinement"] = OptionsJson(RobustRefinementSchema(), *in.robust);
  }
  return out;
}

}  // namespace

DesignKind::Input DesignKind::Read(YamlMap& top) {
  Input in;
  in.verification.integrator = ReadIntegrator(top);
  YamlMap m = top.Map("design");
  in.method = m.Choice("method", DesignMethodNames());
  std::vector<std::string> extra;
  if (in.method != "eigop" && m.Has("constraints")) extra = m.Choices("constraints", ConstraintBlockNames());
  ControllerOptions controller;
  if (in.method != "eigop" && m.Has("controller")) {
    controller.structure = m.Choice("controller", ControllerStructureNames());
  }
  RejectKeysOfOtherMethods(m, in.method, extra, controller.structure);
  if (m.Has("measured_states")) controller.measured_states = m.Choices("measured_states", DesignStateNames());
  controller.measurement_filter_rad_s = m.Number("measurement_filter_rad_s", controller.measurement_filter_rad_s);
  in.pitch_angle_rad = ReadAngleDeg(m, "pitch_angle_deg", 90.0);
  if (in.method == "eigop") {
    ReadEigop(m, &in.eigop);
  } else {
    if (auto start = m.OptionalMap("eigop_start")) {
      ReadEigop(*start, &in.eigop);
      start->RejectUnknownKeys();
      Validate(in.eigop, *start);
    }
    in.solver.algorithm = m.String("solver", in.solver.algorithm);
    ReadOptions(m, SolverOptionSchema(), &in.solver);
    if (std::optional<YamlMap> kkt = m.OptionalMap("kkt")) {
      ReadOptions(*kkt, KktOptionSchema(), &in.solver.kkt);
      kkt->RejectUnknownKeys();
    }
    FormulationOptions& f = in.formulation;
    ReadOptions(m, FormulationOptionSchema(), &f);
    if (m.Has("reference_gains")) f.reference_gains = ReadGains(m, "reference_gains");
    {
      std::vector<std::string> names;
      for (const auto& entry : kTorqueConstraintNames.entries) names.emplace_back(entry.second);
      f.torque_constraint = *kTorqueConstraintNames.Parse(
          m.Choice("torque_constraint", names, kTorqueConstraintNames.Name(f.torque_constraint)));
    }
    f.objective = in.method;  // the objective's blocks decide which blocks may be added
    f.constraints = extra;
    f.controller = controller;
    f.max_natural_frequency_rad_s = m.Number("max_natural_frequency_rad_s", f.max_natural_frequency_rad_s);
    ReadOptions(m, DesignStartsSchema(), &in);
    in.seed = m.Seed("seed", static_cast<std::uint32_t>(in.seed));
    if (m.Has("weights")) f.weights = ReadGains(m, "weights");
    // omega_windows_rad_s: [lo1, hi1, ..., lo4, hi4]; 0 and 1e9 (or more) mean no bound.
    if (m.Has("omega_windows_rad_s")) {
      const std::vector<double> flat =
          m.Numbers("omega_windows_rad_s", 8, "lo1, hi1, ..., lo4, hi4 in rad/s; 0 and 1e9 for none");
      for (int k = 0; k < 4; ++k) {
        f.omega_min_rad_s[k] = flat[2 * k];
        f.omega_max_rad_s[k] = flat[2 * k + 1] >= 1e9 ? FormulationOptions::kNoLimit : flat[2 * k + 1];
      }
    }
    if (m.Has("initial_gains")) in.initial_gains = ReadGains(m, "initial_gains");
  }
  m.RejectUnknownKeys();
  if (auto v = top.OptionalMap("verification")) {
    DesignVerificationInput& ver = in.verification;
    if (v->Has("initial_state")) {
      if (v->HasScalar("initial_state")) {
        if (v->String("initial_state") != "own_maneuver") v->Fail("initial_state", "expected 8 numbers or own_maneuver");
        ver.from_own_maneuver = true;
      } else {
        ver.initial_deviation = ReadState(*v, "initial_state");
      }
    }
    ReadOptions(*v, DesignVerificationSchema(), &ver);
    v->RejectUnknownKeys();
  }
  if (top.Has("models") || top.Has("uncertainty") || top.Has("robust")) in.robust = ReadRobust(top);
  Validate(in, top);
  return in;
}

JobOutcome DesignKind::Run(const Problem& problem, const Input& input, const RunControl& control) {
  const AntennaModel model = MakeModel(problem, input.pitch_angle_rad);
  Input in = input;
  in.control = &control;
  const DesignJobResult r = RunDesignJob(model, in);
  JobOutcome out;
  out.summary = Summary(r);
  out.summary["resolved_options"] = ResolvedOptionsJson(input);
  out.tables.emplace_back("closed_loop.csv", DesignCsv(r));
  if (r.verified) {
    out.plot_csv = "closed_loop.csv";
    out.plots = Plots();
  }
  if (!r.loop_response.empty()) {
    out.tables.emplace_back("loop.csv", LoopResponseCsv(r.loop_response));
    for (PlotSpec& p : LoopPlots("loop.csv")) out.plots.push_back(p);
    if (out.plot_csv.empty()) out.plot_csv = "loop.csv";
  }
  if (r.robust) {
    out.tables.emplace_back("members.csv", RobustMembersCsv(*r.robust));
    if (r.robust->check) {
      out.tables.emplace_back("check.csv", CheckCsv(*r.robust));
      if (r.robust->check->evaluated > 0) {
        out.tables.emplace_back("check_histogram.csv", CheckHistogramCsv(*r.robust->check));
        PlotSpec decay{"check_decay_histogram", "dense check: members by slowest decay rate", "members",
                       {{3, 1.0, "members", false, true}}, 2, "slowest decay rate [1/s]"};
        PlotSpec peak{"check_peak_torque_histogram", "dense check: members by peak torque", "members",
                      {{5, 1.0, "members", false, true}}, 4, "peak torque [Nm]"};
        decay.csv = peak.csv = "check_histogram.csv";
        out.plots.push_back(decay);
        out.plots.push_back(peak);
        if (out.plot_csv.empty()) out.plot_csv = "check_histogram.csv";
      }
    }
  }
  out.success = r.success;
  out.termination = ToString(r.termination);
  if (!r.success) out.failure = "the design ended with " + out.termination + ": " + r.message;
  return out;
}

}  // namespace antenna
