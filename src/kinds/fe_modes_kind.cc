#include "kinds/fe_modes_kind.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>

#include "io/json_format.h"
#include "kinds/option_reading.h"
#include "kinds/problem.h"
#include "kinds/problem_reading.h"
#include "kinds/kind_support.h"

namespace antenna {
namespace {

using nlohmann::json;

json ComplexList(const Eigen::VectorXcd& v, Eigen::Index count) {
  json out = json::array();
  for (Eigen::Index i = 0; i < std::min(count, v.size()); ++i) out.push_back(ComplexJson(v(i)));
  return out;
}

// Damping ratios -Re/|lambda| of the eigenvalues [from, to) with Im >= 0
// (one per mode; a real eigenvalue counts once).
json DampingRatios(const Eigen::VectorXcd& v, Eigen::Index from, Eigen::Index to) {
  json out = json::array();
  for (Eigen::Index i = from; i < std::min(to, v.size()); ++i)
    if (v(i).imag() >= 0.0 && std::abs(v(i)) > 0.0) out.push_back(-v(i).real() / std::abs(v(i)));
  return out;
}

double MaxReal(const Eigen::VectorXcd& v, Eigen::Index from, Eigen::Index to) {
  double worst = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = from; i < std::min(to, v.size()); ++i) worst = std::max(worst, v(i).real());
  return worst;
}

// The 4-DOF variant's four lowest natural frequencies (rigid-body modes are 0).
json FourDofFrequencies(const ModesJobResult& m) {
  json out = json::array();
  for (const Mode& mode : m.analysis.modes) out.push_back(mode.natural_frequency_rad_s);
  return out;
}

// The eigenvalue of [from, to) with the largest real part, as a mode.
json LeastDamped(const Eigen::VectorXcd& v, Eigen::Index from, Eigen::Index to) {
  Eigen::Index at = from;
  for (Eigen::Index i = from; i < std::min(to, v.size()); ++i)
    if (v(i).real() > v(at).real()) at = i;
  const std::complex<double> l = v(at);
  return {{"index", at},
          {"eigenvalue", ComplexJson(l)},
          {"omega_rad_s", std::abs(l.imag())},
          {"decay_rate_per_s", -l.real()},
          {"damping_ratio", std::abs(l) > 0.0 ? -l.real() / std::abs(l) : 0.0}};
}

json Summary(const FeModesJobInput& in, const FeModesJobResult& r) {
  json j;
  j["pitch_angle_rad"] = in.pitch_angle_rad;
  j["structural_damping_ratio"] = in.structural_damping_ratio;
  const BeamMesh& mesh = r.system.mesh;
  j["mesh"] = {{"elements", mesh.elements},
               {"element_length_m", mesh.element_length_m()},
               {"coordinates", r.system.size()},
               {"bending_stiffness_Nm2", mesh.bending_stiffness_Nm2},
               {"mass_per_length_kg_per_m", mesh.mass_per_length_kg_per_m},
               {"nonzeros_stiffness", r.system.stiffness.nonZeros()},
               {"nonzeros_mass", r.system.mass.nonZeros()}};
  const SparseModes& m = r.modes;
  j["eigen_solution"] = {{"termination", ToString(m.termination)},
                         {"modes", m.eigenvalues.size()},
                         {"shift_rad2_per_s2", in.eigen.shift_rad2_per_s2},
                         {"iterations", m.iterations},
                         {"operations", m.operations},
                         {"max_relative_residual", m.max_relative_residual},
                         {"factor_seconds", m.factor_seconds},
                         {"solve_seconds", m.solve_seconds}};
  j["sensors"] = {{"crossover_m", r.crossover_m}, {"crossover_x_over_L", r.crossover_m / mesh.length_m}};
  json fe = json::array();
  for (int i = 0; i < in.modes; ++i) fe.push_back(std::sqrt(std::max(0.0, m.eigenvalues(i))));
  j["frequencies"] = {{"fe_rad_s", fe},
                      {"consistent_rad_s", FourDofFrequencies(r.consistent)},
                      {"report_1992_rad_s", FourDofFrequencies(r.report1992)}};
  j["open_loop"] = {{"eigenvalues", ComplexList(r.open_loop_eigenvalues, 2 * in.modes)},
                    {"max_real_part_per_s", MaxReal(r.open_loop_eigenvalues, 0, r.open_loop_eigenvalues.size())}};
  json controllers = json::array();
  for (const FeControllerResult& c : r.controllers) {
    const Eigen::Index n = c.eigenvalues.size();
    json row;
    row["name"] = c.controller.name;
    row["designed_on"] = ToString(c.controller.designed_on);
    row["gains"] = {{"units_given", kGainUnitNames.Name(c.controller.units)},
                    {"report_units", VectorJson(c.gains_report)},
                    {"si", VectorJson(c.gains_si)}};
    row["controller"] = StateFeedbackJson(c.gains_si);
    row["four_dof"] = {{"eigenvalues", ComplexList(c.four_dof_eigenvalues, 8)},
                       {"damping_ratios", DampingRatios(c.four_dof_eigenvalues, 0, 8)},
                       {"max_real_part_per_s", MaxReal(c.four_dof_eigenvalues, 0, 8)}};
    if (c.four_dof_margins.closed_loop_stable) row["four_dof"]["loop_margins"] = LoopMarginsJson(c.four_dof_margins);
    const double design = MaxReal(c.eigenvalues, 0, 8), all = MaxReal(c.eigenvalues, 0, n);
    row["fe"] = {{"design_modes", ComplexList(c.eigenvalues, 8)},
                 {"design_damping_ratios", DampingRatios(c.eigenvalues, 0, 8)},
                 {"design_modes_max_real_part_per_s", design},
                 {"least_damped_residual", LeastDamped(c.eigenvalues, 8, n)},
                 {"max_real_part_per_s", all},
                 {"stable", all < 0.0},
                 {"truncation_change_per_s", c.truncation_change}};
    // At the motor, through the sensors, on the r modes: absent where the
    // FE closed loop is unstable (no margin is invented for it).
    if (c.margins.closed_loop_stable) row["fe"]["loop_margins"] = LoopMarginsJson(c.margins);
    if (c.fe_response) {
      const FeClippedResponse& f = *c.fe_response;
      json fr = {{"completed", f.completed()},
                 {"termination", ToString(f.termination)},
                 {"rhs_evaluations", f.stats.rhs_evaluations}};
      // A run that stopped early has no peak or settling time of the horizon.
      if (f.completed()) {
        fr["peak_torque_Nm"] = f.peak_torque_Nm;
        fr["saturated"] = f.saturated;
        if (f.settling_time_s >= 0.0) fr["settling_time_s"] = f.settling_time_s;
      } else {
        fr["message"] = f.message;
      }
      json f4 = {{"completed", c.four_dof_completed},
                 {"peak_torque_Nm", c.four_dof_peak_torque_Nm},
                 {"saturated", c.four_dof_saturated}};
      if (c.four_dof_completed && c.four_dof_settling_time_s >= 0.0) f4["settling_time_s"] = c.four_dof_settling_time_s;
      row["response"] = {{"fe", fr}, {"four_dof", f4}};
    }
    controllers.push_back(row);
  }
  j["controllers"] = controllers;
  if (r.slew) {
    const FeManeuverResult& m = r.slew->maneuver;
    j["slew"] = {{"end_time_s", m.end_time_s},
                 {"rhs_evaluations", m.stats.rhs_evaluations},
                 {"steps", m.stats.steps},
                 {"integrator", ToString(FeManeuverIntegrator().method)},
                 {"energy_balance_error", m.energy_balance_error},
                 {"gimbal_angle_rad", m.gimbal_angle_rad},
                 {"top_slope_rad", m.top_slope_rad},
                 {"top_deflection_m", m.q(r.system.top_deflection())},
                 {"dish_bending_rad", m.q(r.system.dish())},
                 {"projection_residual", r.slew->projection_residual},
                 {"projection_residual_rate", r.slew->projection_residual_rate},
                 {"saturation_Nm", in.response.saturation_Nm},
                 {"horizon_s", in.response.horizon_s},
                 {"maneuver_beam_modes", in.response.maneuver_beam_modes},
                 {"response_modes", in.response.modes}};
  }
  if (!r.cantilever.empty()) {
    json cases = json::array();
    for (const FeTipCase& c : r.cantilever) {
      cases.push_back({{"tip_mass_kg", c.tip.mass_kg},
                       {"tip_inertia_kgm2", c.tip.inertia_kgm2},
                       {"omega_rad_s", {c.omega1_rad_s, c.omega2_rad_s}},
                       {"analytic_omega_rad_s", {c.analytic_omega1_rad_s, c.analytic_omega2_rad_s}},
                       {"crossover_x_over_L", c.crossover_x_over_L},
                       {"analytic_crossover_x_over_L", c.analytic_crossover_x_over_L}});
    }
    json conv = json::array();
    for (size_t i = 0; i < r.convergence.size(); ++i) {
      const FeConvergenceRow& c = r.convergence[i];
      json row = {{"elements", c.elements},
                  {"omega1_relative_error", c.omega1_relative_error},
                  {"omega2_relative_error", c.omega2_relative_error}};
      // The observed order log2(e_{n/2} / e_n) while the error is above
      // 1e-12; the energy quotient's rounding stays below 1e-13 up to 512
      // elements, so below 1e-12 a difference is not the order.
      auto order = [&](double coarse, double fine) -> std::optional<double> {
        if (i == 0 || !(fine > 1e-12) || !(coarse > fine)) return std::nullopt;
        return std::log2(coarse / fine);
      };
      if (i > 0) {
        const FeConvergenceRow& p = r.convergence[i - 1];
        if (auto o = order(p.omega1_relative_error, c.omega1_relative_error)) row["omega1_observed_order"] = *o;
        if (auto o = order(p.omega2_relative_error, c.omega2_relative_error)) row["omega2_observed_order"] = *o;
      }
      conv.push_back(row);
    }
    j["cantilever"] = {{"elements", mesh.elements},
                       {"cases", cases},
                       {"crossover_x_over_L", r.cantilever.back().crossover_x_over_L},
                       {"crossover_bare_x_over_L", r.cantilever.front().crossover_x_over_L},
                       {"convergence", conv}};
  }
  return j;
}

std::string FrequenciesCsv(const FeModesJobInput& in, const FeModesJobResult& r) {
  std::ostringstream os;
  os << "mode,fe_rad_s,consistent_rad_s,report_1992_rad_s\n";
  for (int i = 0; i < in.modes; ++i) {
    os << i + 1 << "," << CsvNumber(std::sqrt(std::max(0.0, r.modes.eigenvalues(i))));
    for (const ModesJobResult* m : {&r.consistent, &r.report1992}) {
      os << ",";
      if (i < static_cast<int>(m->analysis.modes.size())) os << CsvNumber(m->analysis.modes[i].natural_frequency_rad_s);
    }
    os << "\n";
  }
  return os.str();
}

std::string ClosedLoopCsv(const FeModesJobResult& r) {
  std::ostringstream os;
  os << "controller,index,part,fe_real_per_s,fe_imag_rad_s,four_dof_real_per_s,four_dof_imag_rad_s\n";
  for (const FeControllerResult& c : r.controllers) {
    for (Eigen::Index i = 0; i < c.eigenvalues.size(); ++i) {
      os << c.controller.name << "," << i << "," << (i < 8 ? "design" : "residual") << ","
         << CsvNumber(c.eigenvalues(i).real()) << "," << CsvNumber(c.eigenvalues(i).imag()) << ",";
      if (i < c.four_dof_eigenvalues.size())
        os << CsvNumber(c.four_dof_eigenvalues(i).real()) << "," << CsvNumber(c.four_dof_eigenvalues(i).imag());
      else
        os << ",";
      os << "\n";
    }
  }
  return os.str();
}

// The first eight mode shapes' deflection along the mast, each scaled to a
// largest deflection of 1.
constexpr int kShapesPlotted = 8;
std::string ModeShapesCsv(const FeModesJobResult& r) {
  const BeamMesh& mesh = r.system.mesh;
  const int shapes = std::min<int>(kShapesPlotted, static_cast<int>(r.modes.vectors.cols()));
  std::vector<double> scale(shapes, 1.0);
  for (int k = 0; k < shapes; ++k) {
    double big = 0.0;
    for (int i = 1; i <= mesh.elements; ++i) big = std::max(big, std::abs(r.modes.vectors(DeflectionIndex(i), k)));
    scale[k] = big > 0.0 ? 1.0 / big : 1.0;
  }
  std::ostringstream os;
  os << "x_over_L";
  for (int k = 0; k < shapes; ++k) os << ",mode" << k + 1;
  os << "\n";
  for (int i = 0; i <= mesh.elements; ++i) {
    os << CsvNumber(static_cast<double>(i) / mesh.elements);
    for (int k = 0; k < shapes; ++k)
      os << "," << CsvNumber(i == 0 ? 0.0 : scale[k] * r.modes.vectors(DeflectionIndex(i), k));
    os << "\n";
  }
  return os.str();
}

std::string ConvergenceCsv(const FeModesJobResult& r) {
  std::ostringstream os;
  os << "elements,omega1_relative_error,omega2_relative_error\n";
  for (const FeConvergenceRow& c : r.convergence)
    os << c.elements << "," << CsvNumber(c.omega1_relative_error) << "," << CsvNumber(c.omega2_relative_error)
       << "\n";
  return os.str();
}

// t, then torque and dish angle of each controller's FE response.
std::string ResponseCsv(const FeModesJobResult& r) {
  std::ostringstream os;
  os << "t_s";
  for (const FeControllerResult& c : r.controllers)
    os << "," << c.controller.name << "_torque_Nm," << c.controller.name << "_dish_angle_rad";
  os << "\n";
  size_t rows = 0;
  for (const FeControllerResult& c : r.controllers) rows = std::max(rows, c.fe_response->t.size());
  const FeClippedResponse* longest = nullptr;
  for (const FeControllerResult& c : r.controllers)
    if (c.fe_response->t.size() == rows) longest = &*c.fe_response;
  for (size_t i = 0; i < rows; ++i) {
    os << CsvNumber(longest->t[i]);
    for (const FeControllerResult& c : r.controllers) {
      const FeClippedResponse& f = *c.fe_response;
      // A diverged response stops early: its later cells stay empty.
      if (i < f.t.size()) os << "," << CsvNumber(f.torque_Nm[i]) << "," << CsvNumber(f.dish_angle_rad[i]);
      else os << ",,";
    }
    os << "\n";
  }
  return os.str();
}

std::vector<PlotSpec> ResponsePlots(const FeModesJobResult& r) {
  PlotSpec torque, dish;
  torque.stem = "response_torque";
  torque.title = "FE mast: motor torque after the slew, clipped closed loop";
  torque.ylabel = "torque [Nm]";
  torque.csv = "response.csv";
  dish.stem = "response_dish_angle";
  dish.title = "FE mast: dish pointing angle after the slew";
  dish.ylabel = "dish angle [urad]";
  dish.csv = "response.csv";
  for (size_t k = 0; k < r.controllers.size(); ++k) {
    const std::string& name = r.controllers[k].controller.name;
    torque.series.push_back({static_cast<int>(2 + 2 * k), 1.0, name});
    dish.series.push_back({static_cast<int>(3 + 2 * k), 1e6, name});
  }
  return {torque, dish};
}

std::vector<PlotSpec> Plots(const FeModesJobResult& r) {
  PlotSpec shapes;
  shapes.stem = "mode_shapes";
  shapes.title = "FE system: mast deflection of the lowest modes";
  shapes.ylabel = "w / max|w|";
  shapes.xlabel = "x / L";
  shapes.csv = "mode_shapes.csv";
  const int n = std::min<int>(kShapesPlotted, static_cast<int>(r.modes.vectors.cols()));
  for (int k = 0; k < n; ++k) shapes.series.push_back({k + 2, 1.0, "mode " + std::to_string(k + 1)});
  return {shapes};
}

FeController ReadController(YamlMap& c) {
  FeController out;
  out.name = c.String("name");
  const std::string variant = c.Choice("designed_on", {"report-1992", "consistent"});
  out.designed_on = variant == "report-1992" ? ModelVariant::kReport1992 : ModelVariant::kConsistent;
  std::vector<std::string> units;
  for (const auto& entry : kGainUnitNames.entries) units.emplace_back(entry.second);
  out.units = *kGainUnitNames.Parse(c.Choice("units", units));
  out.gains = ReadGains(c, "values");
  c.RejectUnknownKeys();
  return out;
}

}  // namespace

FeModesKind::Input FeModesKind::Read(YamlMap& top) {
  Input in;
  if (auto f = top.OptionalMap("fe_modes")) {
    in.pitch_angle_rad = ReadAngleDeg(*f, "pitch_angle_deg", 90.0);
    if (auto mesh = f->OptionalMap("mesh")) {
      ReadOptions(*mesh, FeMeshSchema(), &in);
      in.bending_stiffness_Nm2 = mesh->Number("bending_stiffness_Nm2", in.bending_stiffness_Nm2);
      if (mesh->Has("mass_per_length_kg_per_m"))
        in.mass_per_length_kg_per_m = mesh->Number("mass_per_length_kg_per_m");
      mesh->RejectUnknownKeys();
    }
    ReadOptions(*f, FeModesSchema(), &in);
    in.eigen.shift_rad2_per_s2 = f->Number("shift_rad2_per_s2", in.eigen.shift_rad2_per_s2);
    in.eigen.max_iterations = f->Integer("max_iterations", in.eigen.max_iterations);
    in.eigen.tolerance = f->Number("tolerance", in.eigen.tolerance);
    in.cantilever_check = f->Boolean("cantilever_check", in.cantilever_check);
    if (auto resp = f->OptionalMap("response")) {
      in.response.enabled = resp->Boolean("enabled", true);
      ReadOptions(*resp, FeResponseSchema(), &in.response);
      in.response.maneuver_beam_modes = resp->Integer("maneuver_beam_modes", in.response.maneuver_beam_modes);
      in.response.modes = resp->Integer("modes", in.response.modes);
      resp->RejectUnknownKeys();
    }
    if (f->Has("controllers"))
      for (YamlMap& c : f->MapList("controllers")) in.controllers.push_back(ReadController(c));
    f->RejectUnknownKeys();
  }
  Validate(in, top);
  return in;
}

JobOutcome FeModesKind::Run(const Problem& problem, const Input& input, const RunControl& control) {
  // The 4-DOF model at this pitch angle is checked as every model job checks it.
  MakeModel(problem, input.pitch_angle_rad);
  FeModesJobResult r;
  Input in = input;
  in.control = &control;
  JobOutcome out;
  json resolved;
  resolved["fe_modes"] = OptionsJson(FeModesSchema(), input);
  resolved["fe_modes"]["mesh"] = OptionsJson(FeMeshSchema(), input);
  if (input.response.enabled) resolved["fe_modes"]["response"] = OptionsJson(FeResponseSchema(), input.response);
  try {
    r = RunFeModesJob(problem.system, in);
  } catch (const FeModesInputError& e) {
    throw JobInputError(e.key, e.what());
  } catch (const TimeLimitReached&) {
    // A Lanczos step or the FE slew stopped at the limit: no result, but
    // the summary says what the job was run with.
    out.summary["resolved_options"] = resolved;
    SetTimeLimitEnding(problem, control, &out);
    return out;
  }
  if (!r.modes.success()) {
    out.summary["resolved_options"] = resolved;
    out.summary["eigen_solution"] = {{"termination", ToString(r.modes.termination)},
                                     {"iterations", r.modes.iterations},
                                     {"operations", r.modes.operations}};
    out.success = false;
    out.termination = ToString(r.modes.termination);
    out.failure = std::string("the FE eigen-solution ended with ") + ToString(r.modes.termination) +
                  " after " + std::to_string(r.modes.iterations) + " restarts (fe_modes.max_iterations)";
    return out;
  }
  out.summary = Summary(input, r);
  out.summary["resolved_options"] = resolved;
  if (r.incomplete_slew) {
    // The modes are a result; the responses are not (the slew they start
    // from did not end): exit 3 with the integration's termination.
    const FeManeuverResult& m = *r.incomplete_slew;
    out.summary["slew"] = {{"completed", false}, {"termination", ToString(m.termination)}, {"message", m.message}};
    out.success = false;
    out.termination = ToString(m.termination);
    out.failure = std::string("the FE slew ended with ") + ToString(m.termination) + ": " + m.message;
  }
  out.tables.emplace_back("frequencies.csv", FrequenciesCsv(input, r));
  out.tables.emplace_back("mode_shapes.csv", ModeShapesCsv(r));
  if (!r.controllers.empty()) out.tables.emplace_back("closed_loop.csv", ClosedLoopCsv(r));
  if (!r.convergence.empty()) out.tables.emplace_back("cantilever_convergence.csv", ConvergenceCsv(r));
  out.plot_csv = "mode_shapes.csv";
  out.plots = Plots(r);
  if (r.slew) {
    out.tables.emplace_back("response.csv", ResponseCsv(r));
    for (PlotSpec& spec : ResponsePlots(r)) out.plots.push_back(spec);
  }
  return out;
}

}  // namespace antenna
