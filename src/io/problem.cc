#include "io/problem.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "io/yaml_reader.h"

namespace antenna {

const char* ToString(JobKind kind) {
  switch (kind) {
    case JobKind::kIdentify: return "identify";
    case JobKind::kModes: return "modes";
    case JobKind::kManeuver: return "maneuver";
    case JobKind::kResponse: return "response";
    case JobKind::kDesign: return "design";
  }
  return "unknown";
}

bool ParsePrinted(const std::string& printed, double* value, double* unit) {
  // Accepts [-]digits[.digits][(e|E)[ ]exponent].
  std::string s;
  for (char c : printed)
    if (!std::isspace(static_cast<unsigned char>(c))) s += c;
  size_t i = 0;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  const size_t mantissa_start = i;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  int decimals = 0;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      ++i;
      ++decimals;
    }
  }
  if (i == mantissa_start) return false;
  int exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    char* end = nullptr;
    exponent = static_cast<int>(std::strtol(s.c_str() + i + 1, &end, 10));
    if (end == s.c_str() + i + 1 || *end != '\0') return false;
  } else if (i != s.size()) {
    return false;
  }
  char* end = nullptr;
  std::string normal = s;
  for (char& c : normal)
    if (c == 'E') c = 'e';
  *value = std::strtod(normal.c_str(), &end);
  if (*end != '\0') return false;
  *unit = std::pow(10.0, exponent - decimals);
  return true;
}

namespace {

void ReadMast(YamlMap& m, MastParameters* p) {
  p->length_m = m.Positive("length_m", p->length_m);
  p->mass_per_length_kg_per_m = m.Positive("mass_per_length_kg_per_m", p->mass_per_length_kg_per_m);
  p->tip_mass_kg = m.Positive("tip_mass_kg", p->tip_mass_kg);
  p->tip_offset_m = m.Positive("tip_offset_m", p->tip_offset_m);
  p->length_ratio = m.Positive("length_ratio", p->length_ratio);
  p->base_stiffness_Nm_per_rad = m.Positive("base_stiffness_Nm_per_rad", p->base_stiffness_Nm_per_rad);
  p->joint_stiffness_Nm_per_rad = m.Positive("joint_stiffness_Nm_per_rad", p->joint_stiffness_Nm_per_rad);
  if (m.Has("listing_link_lengths_m")) {
    const std::vector<double> l = m.Numbers("listing_link_lengths_m");
    if (l.size() != 2 || !(l[0] > 0.0) || !(l[1] > 0.0)) {
      m.Fail("listing_link_lengths_m", "expected two positive lengths [L1, L2]");
    }
    p->listing_link1_length_m = l[0];
    p->listing_link2_length_m = l[1];
  }
  m.RejectUnknownKeys();
}

void ReadAntenna(YamlMap& m, AntennaParameters* p) {
  p->boom_length_m = m.Positive("boom_length_m", p->boom_length_m);
  p->boom_mass_kg = m.Positive("boom_mass_kg", p->boom_mass_kg);
  p->dish_arm_length_m = m.Positive("dish_arm_length_m", p->dish_arm_length_m);
  p->dish_mass_kg = m.Positive("dish_mass_kg", p->dish_mass_kg);
  p->dish_stiffness_Nm_per_rad = m.Positive("dish_stiffness_Nm_per_rad", p->dish_stiffness_Nm_per_rad);
  m.RejectUnknownKeys();
}

void ReadGimbal(YamlMap& m, GimbalParameters* p) {
  p->stiffness_Nm_per_rad = m.NonNegative("stiffness_Nm_per_rad", p->stiffness_Nm_per_rad);
  p->damping_Nms_per_rad = m.NonNegative("damping_Nms_per_rad", p->damping_Nms_per_rad);
  m.RejectUnknownKeys();
}

void ReadMastData(YamlMap& m, MastDataParameters* p) {
  p->length_m = m.Positive("length_m", p->length_m);
  p->bending_stiffness_Nm2 = m.Positive("bending_stiffness_Nm2", p->bending_stiffness_Nm2);
  p->bare_omega1_rad_s = m.Positive("bare_omega1_rad_s", p->bare_omega1_rad_s);
  p->bare_omega2_rad_s = m.Positive("bare_omega2_rad_s", p->bare_omega2_rad_s);
  p->offset_structure_mass_kg = m.Positive("offset_structure_mass_kg", p->offset_structure_mass_kg);
  p->platform_mass_kg = m.Positive("platform_mass_kg", p->platform_mass_kg);
  p->offset_structure_inertia_kgm2 =
      m.NonNegative("offset_structure_inertia_kgm2", p->offset_structure_inertia_kgm2);
  p->platform_inertia_kgm2 = m.NonNegative("platform_inertia_kgm2", p->platform_inertia_kgm2);
  p->platform_offset_a_m = m.NonNegative("platform_offset_a_m", p->platform_offset_a_m);
  p->platform_offset_b_m = m.NonNegative("platform_offset_b_m", p->platform_offset_b_m);
  if (!(p->bare_omega1_rad_s < p->bare_omega2_rad_s)) {
    m.Fail("bare_omega2_rad_s", "must be above bare_omega1_rad_s");
  }
  m.RejectUnknownKeys();
}

void ReadIdentify(YamlMap& m, IdentifyJobInput* in) {
  if (auto d = m.OptionalMap("mast_data")) ReadMastData(*d, &in->data);
  if (auto t = m.OptionalMap("targets")) {
    MastIdentificationTargets targets;
    targets.omega1_rad_s = t->Positive("omega1_rad_s", 0.0);
    targets.omega2_rad_s = t->Positive("omega2_rad_s", 0.0);
    targets.crossover_x_over_L = t->Positive("crossover_x_over_L", 0.0);
    if (!(targets.omega1_rad_s < targets.omega2_rad_s)) {
      t->Fail("omega2_rad_s", "must be above omega1_rad_s");
    }
    if (!(targets.crossover_x_over_L < 1.0)) {
      t->Fail("crossover_x_over_L", "must be inside the mast, below 1");
    }
    t->RejectUnknownKeys();
    in->targets = targets;
  }
  if (auto f = m.OptionalMap("mast")) {
    MastModelData mast;
    mast.length_m = f->Positive("length_m", 0.0);
    mast.mass_per_length_kg_per_m = f->Positive("mass_per_length_kg_per_m", 0.0);
    mast.tip_mass_kg = f->Positive("tip_mass_kg", 0.0);
    mast.tip_offset_m = f->Positive("tip_offset_m", 0.0);
    f->RejectUnknownKeys();
    in->mast = mast;
  }
  if (auto s = m.OptionalMap("starts")) {
    if (s->Has("length_ratios")) in->options.initial_length_ratios = s->Numbers("length_ratios");
    if (s->Has("stiffnesses_Nm_per_rad"))
      in->options.initial_stiffnesses_Nm_per_rad = s->Numbers("stiffnesses_Nm_per_rad");
    in->options.max_iterations = s->Integer("max_iterations", in->options.max_iterations);
    std::string error;
    if (!in->options.IsValid(&error)) ThrowProblemError(s->file(), s->line(), "identify.starts", error);
    s->RejectUnknownKeys();
  }
  m.RejectUnknownKeys();
}

IntegratorOptions ReadIntegrator(YamlMap& m) {
  IntegratorOptions o;
  const std::string method = m.Choice(
      "method", {"bulirsch_stoer_dense", "bulirsch_stoer", "dopri5", "fehlberg78"},
      "bulirsch_stoer_dense");
  o.method = method == "dopri5"           ? IntegratorMethod::kDopri5
             : method == "fehlberg78"     ? IntegratorMethod::kFehlberg78
             : method == "bulirsch_stoer" ? IntegratorMethod::kBulirschStoer
                                          : IntegratorMethod::kBulirschStoerDense;
  o.relative_tolerance = m.Positive("rtol", o.relative_tolerance);
  if (!(o.relative_tolerance < 1.0)) m.Fail("rtol", "must be below 1");
  o.absolute_tolerance = m.Positive("atol", o.absolute_tolerance);
  o.max_steps = m.Integer("max_steps", o.max_steps);
  if (o.max_steps < 1) m.Fail("max_steps", "must be at least 1");
  o.initial_step_s = m.Positive("initial_step_s", o.initial_step_s);
  m.RejectUnknownKeys();
  return o;
}

State ReadState(YamlMap& m, const std::string& key) {
  const std::vector<double> v = m.Numbers(key);
  if (v.size() != 8) {
    m.Fail(key, "expected 8 numbers (th1..th4 [rad], th1'..th4' [rad/s]), got " +
                    std::to_string(v.size()));
  }
  State x{};
  std::copy(v.begin(), v.end(), x.begin());
  return x;
}

int ReadOutputPoints(YamlMap& m, int fallback) {
  const int n = m.Integer("output_points", fallback);
  if (n < 2) m.Fail("output_points", "must be at least 2");
  return n;
}

void ReadManeuver(YamlMap& m, ManeuverJobInput* in) {
  YamlMap prof = m.Map("profile");
  ProfileSpec& p = in->profile;
  const std::string type =
      prof.Choice("type", {"bang_bang", "bang_coast_bang", "piecewise"});
  if (type == "bang_bang") {
    p.type = ProfileSpec::Type::kBangBang;
    p.torque_Nm = prof.Positive("torque_Nm", p.torque_Nm);
    p.angle_rad = prof.Positive("angle_deg", 90.0) * std::numbers::pi / 180.0;
  } else if (type == "bang_coast_bang") {
    p.type = ProfileSpec::Type::kBangCoastBang;
    p.torque_Nm = prof.Positive("torque_Nm", p.torque_Nm);
    p.switch_off_s = prof.Positive("switch_off_s", 0.0);
    p.switch_on_s = prof.Positive("switch_on_s", 0.0);
    if (!(p.switch_on_s > p.switch_off_s)) {
      prof.Fail("switch_on_s", "switch times out of order: switch_on_s must follow switch_off_s");
    }
  } else {
    p.type = ProfileSpec::Type::kPiecewise;
    p.piecewise.switch_times_s = {0.0};
    for (YamlMap& seg : prof.MapList("segments")) {
      const double until = seg.Number("until_s");
      if (!(until > p.piecewise.switch_times_s.back())) {
        seg.Fail("until_s", "switch times out of order: each until_s must exceed the previous");
      }
      p.piecewise.switch_times_s.push_back(until);
      p.piecewise.torques_Nm.push_back(seg.Number("torque_Nm"));
      seg.RejectUnknownKeys();
    }
    if (p.piecewise.torques_Nm.empty()) prof.Fail("segments", "needs at least one segment");
  }
  prof.RejectUnknownKeys();
  in->free_time_s = m.NonNegative("free_time_s", in->free_time_s);
  in->output_points = ReadOutputPoints(m, in->output_points);
  if (m.Has("initial_state")) in->initial_state = ReadState(m, "initial_state");
  m.RejectUnknownKeys();
}

void ReadResponse(YamlMap& m, Problem* p) {
  ResponseJobInput& in = p->response;
  const std::string plant = m.Choice("plant", {"linear", "nonlinear"}, "linear");
  in.plant = plant == "linear" ? ResponseJobInput::Plant::kLinear
                               : ResponseJobInput::Plant::kNonlinear;
  in.pitch_angle_rad = m.Number("pitch_angle_deg", 90.0) * std::numbers::pi / 180.0;
  if (m.Has("initial_state")) in.initial_deviation = ReadState(m, "initial_state");
  in.horizon_s = m.Positive("horizon_s", in.horizon_s);
  in.output_points = ReadOutputPoints(m, in.output_points);
  if (auto g = m.OptionalMap("gains")) {
    p->gain_units = g->Choice("units", {"report", "si"});
    const std::vector<double> v = g->Numbers("values");
    if (v.size() != 8) {
      g->Fail("values", "expected 8 gains (th1..th4, th1'..th4'), got " + std::to_string(v.size()));
    }
    p->gains_as_given = Vector8d(v.data());
    g->RejectUnknownKeys();
  }
  if (m.Has("saturation_Nm")) in.saturation_Nm = m.Positive("saturation_Nm", 0.0);
  m.RejectUnknownKeys();
}

Vector8d ReadGains(YamlMap& m, const std::string& key) {
  const std::vector<double> v = m.Numbers(key);
  if (v.size() != 8) {
    m.Fail(key, "expected 8 gains (th1..th4, th1'..th4'), got " + std::to_string(v.size()));
  }
  Vector8d g;
  for (int i = 0; i < 8; ++i) g(i) = v[i];
  return g;
}

void ReadDesign(YamlMap& m, DesignJobInput* in) {
  in->method = m.Choice("method", {"eigop", "min_norm", "max_decay", "min_peak_torque"});
  if (in->method != "eigop") {
    const std::string solver = m.String("solver", "LD_SLSQP");
    if (solver != "ipopt" && !IsKnownNloptAlgorithm(solver)) {
      m.Fail("solver", "unknown algorithm '" + solver +
                           "' (LD_SLSQP, LD_MMA, LD_CCSAQ, LN_COBYLA, AUGLAG, ipopt)");
    }
    in->solver.algorithm = solver;
    in->solver.relative_tolerance = m.Positive("solver_tolerance", in->solver.relative_tolerance);
    in->solver.max_evaluations = m.Integer("max_evaluations", in->solver.max_evaluations);
    if (in->solver.max_evaluations < 1) m.Fail("max_evaluations", "must be at least 1");
    FormulationOptions& f = in->formulation;
    f.min_damping_ratio = m.Number("min_damping_ratio", f.min_damping_ratio);
    if (!(f.min_damping_ratio > 0.0 && f.min_damping_ratio < 1.0)) {
      m.Fail("min_damping_ratio", "a damping ratio must be in (0, 1)");
    }
    f.max_torque_Nm = m.Positive("max_torque_Nm", f.max_torque_Nm);
    f.horizon_s = m.Positive("horizon_s", f.horizon_s);
    f.samples = m.Integer("samples", f.samples);
    if (f.samples < 2) m.Fail("samples", "must be at least 2");
    if (m.Has("reference_gains")) f.reference_gains = ReadGains(m, "reference_gains");
    f.gain_bound = m.Positive("gain_bound", f.gain_bound);
    // omega_windows_rad_s: [lo1, hi1, ..., lo4, hi4] for modes 1..4;
    // 0 and 1e9 (or more) mean no bound.
    if (m.Has("omega_windows_rad_s")) {
      const std::vector<double> flat = m.Numbers("omega_windows_rad_s");
      if (flat.size() != 8) {
        m.Fail("omega_windows_rad_s", "expected 8 numbers: [lo1, hi1, ..., lo4, hi4] in rad/s (use 0 and 1e9 for none)");
      }
      for (int k = 0; k < 4; ++k) {
        f.omega_min_rad_s[k] = flat[2 * k];
        f.omega_max_rad_s[k] = flat[2 * k + 1] >= 1e9 ? FormulationOptions::kNoLimit : flat[2 * k + 1];
        if (!(f.omega_min_rad_s[k] >= 0.0 && f.omega_max_rad_s[k] > f.omega_min_rad_s[k])) {
          m.Fail("omega_windows_rad_s", "each window needs 0 <= lo < hi");
        }
      }
    }
  }
  in->pitch_angle_rad = m.Number("pitch_angle_deg", 90.0) * std::numbers::pi / 180.0;
  EigopOptions& e = in->eigop;
  if (m.Has("modes")) {
    e.modes.clear();
    for (double v : m.Numbers("modes")) {
      if (v != std::floor(v) || v < 1 || v > 4) m.Fail("modes", "modes are numbered 1 to 4");
      e.modes.push_back(static_cast<int>(v) - 1);
    }
  }
  if (m.Has("damping_ratio")) {
    const double beta = m.Number("damping_ratio");
    if (!(beta > 0.0 && beta < 1.0)) m.Fail("damping_ratio", "a target damping ratio must be in (0, 1)");
    e.damping_ratios.assign(e.modes.size(), beta);
  } else {
    e.damping_ratios.assign(e.modes.size(), 0.1);
  }
  e.target_frequencies = m.Boolean("target_frequencies", e.target_frequencies);
  e.homotopy_steps = m.Integer("homotopy_steps", e.homotopy_steps);
  if (e.homotopy_steps < 1) m.Fail("homotopy_steps", "must be at least 1");
  e.max_inner_iterations = m.Integer("max_inner_iterations", e.max_inner_iterations);
  if (e.max_inner_iterations < 1) m.Fail("max_inner_iterations", "must be at least 1");
  e.tolerance = m.Positive("tolerance", e.tolerance);
  if (m.Has("weights")) {
    e.weights = ReadGains(m, "weights");
    if (!(e.weights.array() > 0.0).all()) m.Fail("weights", "weights must be positive");
    in->formulation.weights = e.weights;
  }
  if (m.Has("initial_gains")) {
    if (in->method == "eigop") {
      e.initial_gains = ReadGains(m, "initial_gains");
    } else {
      in->initial_gains = ReadGains(m, "initial_gains");
    }
  }
  m.RejectUnknownKeys();
}

void ReadVerification(YamlMap& m, DesignVerificationInput* v) {
  if (m.Has("initial_state")) {
    if (m.HasScalar("initial_state")) {
      if (m.String("initial_state") != "own_maneuver") {
        m.Fail("initial_state", "expected 8 numbers or own_maneuver");
      }
      v->from_own_maneuver = true;
    } else {
      v->initial_deviation = ReadState(m, "initial_state");
    }
  }
  v->horizon_s = m.Positive("horizon_s", v->horizon_s);
  v->output_points = ReadOutputPoints(m, v->output_points);
  v->saturation_Nm = m.Positive("saturation_Nm", v->saturation_Nm);
  m.RejectUnknownKeys();
}

PublishedValue ReadPublished(YamlMap& m) {
  PublishedValue v;
  v.line = m.line();
  v.quantity = m.String("quantity");
  v.path = m.String("path");
  if (v.path.empty() || v.path[0] != '/') m.Fail("path", "expected a JSON pointer such as /modes/1/omega_rad_s");
  v.printed = m.String("printed");
  double unit = 0.0;
  if (!ParsePrinted(v.printed, &v.value, &unit)) m.Fail("printed", "expected a number as the report prints it");
  v.tolerance_abs = unit;
  v.checked = m.Boolean("check", true);
  if (m.Has("tolerance_rel")) {
    const double rel = m.Positive("tolerance_rel", 1.0);
    v.tolerance_abs = rel * std::abs(v.value);
  }
  v.why = m.String("why", "");
  if ((!v.checked || m.Has("tolerance_rel")) && v.why.empty()) {
    m.Fail("why", "a non-default tolerance or an unchecked row needs its reason");
  }
  m.RejectUnknownKeys();
  return v;
}

}  // namespace

Problem LoadProblem(const std::string& file) {
  YamlMap top = LoadYamlMap(file);
  Problem p;
  p.file = file;
  const std::string stem = std::filesystem::path(file).stem().string();
  p.name = top.String("name", stem);
  if (p.name.empty() || p.name.find("..") != std::string::npos || p.name[0] == '/') {
    top.Fail("name", "expected a relative name such as report-1992/modes-free");
  }
  p.description = top.String("description", "");
  const std::string kind =
      top.Choice("kind", {"identify", "modes", "maneuver", "response", "design"});
  p.kind = kind == "identify"   ? JobKind::kIdentify
           : kind == "modes"    ? JobKind::kModes
           : kind == "maneuver" ? JobKind::kManeuver
           : kind == "response" ? JobKind::kResponse
                                : JobKind::kDesign;
  p.plots = top.Boolean("plots", false);
  if (p.kind != JobKind::kIdentify) {
    const std::string variant =
        top.Choice("variant", {"report-1992", "consistent"}, "consistent");
    p.variant = variant == "report-1992" ? ModelVariant::kReport1992 : ModelVariant::kConsistent;
  } else if (top.Has("variant")) {
    top.Fail("variant", "the identification (section 2) does not depend on the model variant");
  }

  if (p.kind != JobKind::kIdentify) {
    if (auto model = top.OptionalMap("model")) {
      p.model_line = model->line();
      if (auto m = model->OptionalMap("mast")) ReadMast(*m, &p.system.mast);
      if (auto a = model->OptionalMap("antenna")) ReadAntenna(*a, &p.system.antenna);
      if (auto g = model->OptionalMap("gimbal")) ReadGimbal(*g, &p.system.gimbal);
      model->RejectUnknownKeys();
      if (p.variant == ModelVariant::kConsistent && p.system.mast.listing_link1_length_m) {
        ThrowProblemError(file, p.model_line, "model.mast.listing_link_lengths_m",
                          "belongs to the report-1992 variant; the consistent variant "
                          "takes L1, L2 from length_ratio");
      }
    }
  }
  if (p.kind == JobKind::kModes) {
    p.pitch_angle_rad = std::numbers::pi / 2;
    if (auto modes = top.OptionalMap("modes")) {
      p.pitch_angle_rad = modes->Number("pitch_angle_deg", 90.0) * std::numbers::pi / 180.0;
      modes->RejectUnknownKeys();
    }
  } else if (p.kind == JobKind::kIdentify) {
    if (auto identify = top.OptionalMap("identify")) ReadIdentify(*identify, &p.identify);
  } else {
    IntegratorOptions integrator;
    if (auto i = top.OptionalMap("integrator")) integrator = ReadIntegrator(*i);
    if (p.kind == JobKind::kManeuver) {
      p.maneuver.integrator = integrator;
      YamlMap maneuver = top.Map("maneuver");
      ReadManeuver(maneuver, &p.maneuver);
    } else if (p.kind == JobKind::kResponse) {
      p.response.integrator = integrator;
      if (auto r = top.OptionalMap("response")) ReadResponse(*r, &p);
    } else {
      p.design.verification.integrator = integrator;
      YamlMap design = top.Map("design");
      ReadDesign(design, &p.design);
      if (auto v = top.OptionalMap("verification")) ReadVerification(*v, &p.design.verification);
    }
  }
  if (top.Has("published")) {
    for (YamlMap& row : top.MapList("published")) p.published.push_back(ReadPublished(row));
  }
  top.RejectUnknownKeys();
  return p;
}

}  // namespace antenna
