#include "kinds/identify_kind.h"

#include <sstream>

#include "io/json_format.h"
#include "kinds/problem.h"
#include "io/yaml_reader.h"

namespace antenna {
namespace {

using nlohmann::json;

void ReadMastData(YamlMap& m, MastDataParameters* p) {
  p->length_m = m.Number("length_m", p->length_m);
  p->bending_stiffness_Nm2 = m.Number("bending_stiffness_Nm2", p->bending_stiffness_Nm2);
  p->bare_omega1_rad_s = m.Number("bare_omega1_rad_s", p->bare_omega1_rad_s);
  p->bare_omega2_rad_s = m.Number("bare_omega2_rad_s", p->bare_omega2_rad_s);
  p->offset_structure_mass_kg = m.Number("offset_structure_mass_kg", p->offset_structure_mass_kg);
  p->platform_mass_kg = m.Number("platform_mass_kg", p->platform_mass_kg);
  p->offset_structure_inertia_kgm2 = m.Number("offset_structure_inertia_kgm2", p->offset_structure_inertia_kgm2);
  p->platform_inertia_kgm2 = m.Number("platform_inertia_kgm2", p->platform_inertia_kgm2);
  p->platform_offset_a_m = m.Number("platform_offset_a_m", p->platform_offset_a_m);
  p->platform_offset_b_m = m.Number("platform_offset_b_m", p->platform_offset_b_m);
  m.RejectUnknownKeys();
}

json Summary(const IdentifyJobResult& r) {
  json j;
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
  j["identification"]["termination"] = ToString(s.termination);
  j["identification"]["message"] = s.message;
  j["identification"]["starts"] = s.starts;
  j["identification"]["converged_starts"] = s.converged_starts;
  j["identification"]["iterations"] = s.total_iterations;
  j["identification"]["selection_reason"] = s.selection_reason;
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
  // Without a root there is no identified mast: the keys are absent.
  if (s.selected >= 0) {
    j["identification"]["selected"] = s.selected;
    const MastRoot& sel = s.roots[s.selected];
    j["mast"]["lambda1_Nm_per_rad"] = sel.lambda1_Nm_per_rad;
    j["mast"]["lambda2_Nm_per_rad"] = sel.lambda2_Nm_per_rad;
    j["mast"]["R"] = sel.length_ratio;
  }
  return j;
}

std::string RootsCsv(const IdentifyJobResult& r) {
  std::ostringstream os;
  os << "root,lambda1_Nm_per_rad,lambda2_Nm_per_rad,R,max_residual,starts,selected\n";
  const MastIdentificationSummary& s = r.identification;
  for (size_t i = 0; i < s.roots.size(); ++i) {
    const MastRoot& root = s.roots[i];
    os << i << "," << CsvNumber(root.lambda1_Nm_per_rad) << "," << CsvNumber(root.lambda2_Nm_per_rad) << ","
       << CsvNumber(root.length_ratio) << "," << CsvNumber(root.residual) << "," << root.starts << ","
       << (static_cast<int>(i) == s.selected ? "yes" : "no") << "\n";
  }
  return os.str();
}

std::string TipCasesCsv(const IdentifyJobResult& r) {
  std::ostringstream os;
  os << "tip_mass_kg,tip_inertia_kgm2,omega1_rad_s,omega2_rad_s\n";
  for (const TipCase& c : r.cases) {
    os << CsvNumber(c.tip.mass_kg) << "," << CsvNumber(c.tip.inertia_kgm2) << "," << CsvNumber(c.omega1_rad_s)
       << "," << CsvNumber(c.omega2_rad_s) << "\n";
  }
  return os.str();
}

}  // namespace

IdentifyKind::Input IdentifyKind::Read(YamlMap& top) {
  Input in;
  std::optional<YamlMap> m = top.OptionalMap("identify");
  if (!m) return in;
  if (auto d = m->OptionalMap("mast_data")) ReadMastData(*d, &in.data);
  if (auto t = m->OptionalMap("targets")) {
    MastIdentificationTargets targets;
    targets.omega1_rad_s = t->Number("omega1_rad_s");
    targets.omega2_rad_s = t->Number("omega2_rad_s");
    targets.crossover_x_over_L = t->Number("crossover_x_over_L");
    t->RejectUnknownKeys();
    in.targets = targets;
  }
  if (auto f = m->OptionalMap("mast")) {
    MastModelData mast;
    mast.length_m = f->Number("length_m");
    mast.mass_per_length_kg_per_m = f->Number("mass_per_length_kg_per_m");
    mast.tip_mass_kg = f->Number("tip_mass_kg");
    mast.tip_offset_m = f->Number("tip_offset_m");
    f->RejectUnknownKeys();
    in.mast = mast;
  }
  if (auto s = m->OptionalMap("starts")) {
    if (s->Has("length_ratios")) in.options.initial_length_ratios = s->Numbers("length_ratios");
    if (s->Has("stiffnesses_Nm_per_rad")) in.options.initial_stiffnesses_Nm_per_rad = s->Numbers("stiffnesses_Nm_per_rad");
    in.options.max_iterations = s->Integer("max_iterations", in.options.max_iterations);
    s->RejectUnknownKeys();
  }
  m->RejectUnknownKeys();
  Validate(in, *m);
  return in;
}

JobOutcome IdentifyKind::Run(const Problem&, const Input& input, const RunControl& control) {
  Input in = input;
  in.options.control = &control;
  const IdentifyJobResult r = RunIdentifyJob(in);
  JobOutcome out;
  out.summary = Summary(r);
  out.tables.emplace_back("roots.csv", RootsCsv(r));
  out.tables.emplace_back("cantilever.csv", TipCasesCsv(r));
  out.termination = ToString(r.identification.termination);
  if (r.identification.termination == IdentificationTermination::kTimeLimit) {
    out.success = false;
    out.failure = "the mast identification was stopped: " + r.identification.message;
  } else if (r.identification.termination != IdentificationTermination::kConverged) {
    out.success = false;
    out.failure = "the mast identification found no root: " + r.identification.message;
  }
  return out;
}

}  // namespace antenna
