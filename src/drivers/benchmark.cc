#include "drivers/benchmark.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "drivers/run_job.h"

namespace antenna {

bool BenchmarkOptions::IsValid(std::string* error) const {
  if (repeats < 1) {
    if (error) *error = "repeats must be at least 1";
    return false;
  }
  if (!(max_solver_time_s > 0.0)) {
    if (error) *error = "max_solver_time_s must be positive";
    return false;
  }
  return true;
}

std::vector<BenchmarkVariant> EnumerateBenchmarkVariants(const BenchmarkOptions& o) {
  namespace fs = std::filesystem;
  static const char* kSolvers[] = {"LD_SLSQP", "LD_MMA", "LD_CCSAQ", "LN_COBYLA", "AUGLAG", "ipopt"};
  std::vector<BenchmarkVariant> out;
  for (const std::string& dir : o.problem_dirs) {
    const std::vector<std::string> files = ProblemFilesIn(dir);
    for (const std::string& file : files) {
      const Problem p = LoadProblem(file);
      if (!o.problem_filter.empty() && p.name.find(o.problem_filter) == std::string::npos) continue;
      auto add = [&](const std::string& kind, const std::string& method, const std::string& solver,
                     std::function<void(Problem*)> apply) {
        const std::string label = method + " " + solver;
        if (!o.method_filter.empty() && label.find(o.method_filter) == std::string::npos) return;
        out.push_back({p.name, kind, method, solver, p, std::move(apply)});
      };
      if (std::holds_alternative<ManeuverJobInput>(p.input)) {
        // Every integrator the toolkit offers (sim/integrator.h).
        for (const auto& [m, name] : kIntegratorMethodNames.entries) {
          add("maneuver", "integration", std::string(name), [m = m, o](Problem* q) {
            auto& integrator = std::get<ManeuverJobInput>(q->input).integrator;
            integrator.method = m;
            integrator.relative_tolerance = o.maneuver_rtol;
            integrator.absolute_tolerance = o.maneuver_atol;
          });
        }
      } else if (std::holds_alternative<DesignJobInput>(p.input) && !std::get<DesignJobInput>(p.input).robust) {
        // (A robust design is measured by its own summary: design/robust.md.)
        const std::string method = std::get<DesignJobInput>(p.input).method;
        if (method == "eigop") {
          for (int n1 : {3, 5, 10, 20, 30}) {
            add("design", "eigop N1=" + std::to_string(n1), "bodden-junkins",
                [n1](Problem* q) { std::get<DesignJobInput>(q->input).eigop.homotopy_steps = n1; });
          }
        }
        // The optimization formulations on this problem's plant and state:
        // its own formulation, and min_norm on the EIGOP problem.
        const std::string formulation = method == "eigop" ? "min_norm" : method;
        for (const char* solver : kSolvers) {
          add("design", formulation, solver, [formulation, solver, o](Problem* q) {
            DesignJobInput& d = std::get<DesignJobInput>(q->input);
            d.method = formulation;
            d.solver.algorithm = solver;
            d.solver.max_time_s = o.max_solver_time_s;
          });
        }
      }
    }
  }
  return out;
}

namespace {

struct RunOutcome {
  bool ok = false;          ///< the child finished and wrote a summary
  nlohmann::json summary;
  double wall_s = 0.0;
  long peak_rss_kb = 0;
};

// Runs the problem in a forked child; the summary comes back through a pipe.
RunOutcome RunInChild(const Problem& problem) {
  RunOutcome r;
  int fds[2];
  if (pipe(fds) != 0) return r;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    std::string text;
    try {
      const auto start = std::chrono::steady_clock::now();
      nlohmann::json s = RunProblem(problem).summary;
      s["bench_wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      text = s.dump();
    } catch (const std::exception& e) {
      text = nlohmann::json{{"bench_error", e.what()}}.dump();
    }
    size_t off = 0;
    while (off < text.size()) {
      const ssize_t w = write(fds[1], text.data() + off, text.size() - off);
      if (w <= 0) break;
      off += static_cast<size_t>(w);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::string text;
  char buf[65536];
  ssize_t n;
  while ((n = read(fds[0], buf, sizeof buf)) > 0) text.append(buf, static_cast<size_t>(n));
  close(fds[0]);
  int status = 0;
  struct rusage usage {};
  wait4(pid, &status, 0, &usage);
  r.peak_rss_kb = usage.ru_maxrss;
  if (!WIFEXITED(status) || text.empty()) return r;
  r.summary = nlohmann::json::parse(text, nullptr, false);
  if (r.summary.is_discarded() || r.summary.contains("bench_error")) return r;
  r.ok = true;
  r.wall_s = r.summary.value("bench_wall_time_s", 0.0);
  return r;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

nlohmann::json RunBenchmarkVariant(const BenchmarkVariant& v, int repeats) {
  Problem p = v.base;
  v.apply(&p);
  nlohmann::json row = {{"problem", v.problem}, {"kind", v.kind}, {"method", v.method},
                        {"solver", v.solver}, {"repeats", repeats}};
  std::vector<double> ok_times, failed_times;
  long peak_rss = 0;
  nlohmann::json last;
  bool all_ok = true;
  std::string error;
  for (int i = 0; i < repeats; ++i) {
    const RunOutcome r = RunInChild(p);
    peak_rss = std::max(peak_rss, r.peak_rss_kb);
    bool success = r.ok;
    if (r.ok) {
      last = r.summary;
      if (v.kind == "design") success = r.summary.value("success", false);
      if (v.kind == "maneuver") success = r.summary.value("termination", "") == "completed";
    } else {
      error = "the run did not finish";
    }
    // The time of the job's own work: the design, or the whole simulation.
    const double t = !r.ok ? 0.0
                     : v.kind == "design" ? r.summary.value("design_wall_time_s", r.wall_s)
                                          : r.summary.value("simulation_wall_time_s", r.wall_s);
    (success ? ok_times : failed_times).push_back(t);
    all_ok = all_ok && success;
  }
  row["success"] = all_ok;
  row["peak_rss_MB"] = peak_rss / 1024.0;
  if (!ok_times.empty() && all_ok) {
    row["wall_time_median_s"] = Median(ok_times);
    row["wall_time_min_s"] = *std::min_element(ok_times.begin(), ok_times.end());
    row["wall_time_max_s"] = *std::max_element(ok_times.begin(), ok_times.end());
  } else {
    row["wall_time_median_s"] = nullptr;  // a failure is not timed as a success
    if (!failed_times.empty()) row["failed_run_wall_time_s"] = Median(failed_times);
  }
  if (!error.empty()) row["error"] = error;
  if (last.is_null()) return row;
  if (v.kind == "design") {
    row["termination"] = last["termination"];
    row["iterations"] = last["iterations"];
    row["evaluations"] = last["evaluations"];
    row["constraint_violation"] = last["constraint_violation"];
    row["slowest_decay_rate_per_s"] = last["closed_loop"]["slowest_decay_rate_per_s"];
    row["peak_torque_Nm"] = last["peak_torque_Nm"];
    row["settling_time_s"] = last["settling_time_s"];
    // The objective in natural units (the summary's, the best start's), and
    // over the starts: how many converged, the spread of their objectives,
    // the median time of one start.
    row["objective"] = last.contains("objective") ? last["objective"] : nlohmann::json();
    if (last.contains("starts")) {
      const nlohmann::json& starts = last["starts"];
      row["starts"] = starts.size();
      std::vector<double> objectives, times;
      for (const auto& s : starts) {
        times.push_back(s.value("wall_time_s", 0.0));
        if (s.value("termination", "") == "converged" && s.contains("objective") &&
            s.value("constraint_violation", 1.0) <= 1e-6) {
          objectives.push_back(s["objective"].get<double>());
        }
      }
      row["converged_starts"] = objectives.size();
      if (!objectives.empty()) {
        row["objective_min"] = *std::min_element(objectives.begin(), objectives.end());
        row["objective_max"] = *std::max_element(objectives.begin(), objectives.end());
      }
      if (!times.empty()) row["start_time_median_s"] = Median(times);
    }
  } else {
    row["termination"] = last["termination"];
    row["iterations"] = last["integrator"]["steps"];
    row["evaluations"] = last["integrator"]["rhs_evaluations"];
    row["energy_balance_error"] = last["energy"]["balance_error"];
    row["energy_drift_after_maneuver"] = last["energy"]["relative_drift_after_maneuver"];
  }
  return row;
}

nlohmann::json RunBenchmarks(const BenchmarkOptions& o,
                             const std::function<void(const std::string&)>& progress) {
  std::string error;
  if (!o.IsValid(&error)) throw std::invalid_argument(error);
  const std::vector<BenchmarkVariant> variants = EnumerateBenchmarkVariants(o);
  nlohmann::json rows = nlohmann::json::array();
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < variants.size(); ++i) {
    const BenchmarkVariant& v = variants[i];
    rows.push_back(RunBenchmarkVariant(v, o.repeats));
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double left = elapsed / (i + 1) * (variants.size() - i - 1);
    char line[256];
    std::snprintf(line, sizeof line, "[%zu/%zu] %s: %s %s: %s (about %.0f s left)", i + 1,
                  variants.size(), v.problem.c_str(), v.method.c_str(), v.solver.c_str(),
                  rows.back()["success"].get<bool>() ? "ok" : "FAILED", left);
    progress(line);
  }
  return rows;
}

namespace {
std::string Num(const nlohmann::json& v, const char* fmt) {
  if (v.is_null()) return "-";
  char b[64];
  std::snprintf(b, sizeof b, fmt, v.get<double>());
  return b;
}
}  // namespace

OutputFiles BenchmarkFiles(const nlohmann::json& rows, const BenchmarkOptions& o) {
  std::ostringstream md;
  md << "# Benchmarks of solver variants\n\n"
     << "Generated by `antenna bench` (" << o.repeats << " repetitions each, every repetition in "
     << "its own process; wall time of the job's own work: the design, or the integration of the maneuver; "
     << "median and [min, max] of the successful runs only; optimizations capped at "
     << o.max_solver_time_s << " s; maneuvers at rtol " << o.maneuver_rtol << ", atol "
     << o.maneuver_atol << "). The constraint violation is the design job's re-check, not the "
     << "solver's word. Peak memory is the child process's maximum resident set.\n\n"
     << "The objective is the design's, in natural units (decay rate 1/s, peak torque Nm on the "
     << "fine grid, or the weighted gain change); the starts column is converged starts (with the "
     << "re-check passed) / starts, the spread is the range of their objectives, one start is the "
     << "median design time of one start in the last repetition, the wall time is the whole "
     << "multi-start design (starts run on all cores, Ipopt one at a time).\n\n"
     << "The design engine's targets, each measured with the reason where it is not met: "
     << "results/targets.md.\n\n"
     << "| problem | method | solver | success | termination | starts | objective | spread over starts | "
        "iterations | evaluations | violation | slowest decay [1/s] | peak torque [Nm] | one start [s] | "
        "wall median [s] | [min, max] | peak memory [MB] |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    md << "| " << r["problem"].get<std::string>() << " | " << r["method"].get<std::string>() << " | "
       << r["solver"].get<std::string>() << " | " << (r["success"].get<bool>() ? "yes" : "**no**")
       << " | " << (r.contains("termination") ? r["termination"].get<std::string>() : "-") << " | "
       << (r.contains("starts") ? r["converged_starts"].dump() + "/" + r["starts"].dump() : "-") << " | "
       << Num(r.value("objective", nlohmann::json()), "%.5g") << " | "
       << (r.contains("objective_min")
               ? "[" + Num(r["objective_min"], "%.4g") + ", " + Num(r["objective_max"], "%.4g") + "]"
               : std::string("-"))
       << " | " << (r.contains("iterations") ? r["iterations"].dump() : "-") << " | "
       << (r.contains("evaluations") ? r["evaluations"].dump() : "-") << " | "
       << Num(r.value("constraint_violation", nlohmann::json()), "%.1e") << " | "
       << Num(r.value("slowest_decay_rate_per_s", nlohmann::json()), "%.4f") << " | "
       << Num(r.value("peak_torque_Nm", nlohmann::json()), "%.2f") << " | "
       << Num(r.value("start_time_median_s", nlohmann::json()), "%.4f") << " | "
       << Num(r["wall_time_median_s"], "%.4f") << " | "
       << (r.contains("wall_time_min_s")
               ? "[" + Num(r["wall_time_min_s"], "%.4f") + ", " + Num(r["wall_time_max_s"], "%.4f") + "]"
               : (r.contains("failed_run_wall_time_s")
                      ? "failed run: " + Num(r["failed_run_wall_time_s"], "%.3f")
                      : std::string("-")))
       << " | " << Num(r["peak_rss_MB"], "%.1f") << " |\n";
  }
  return {{"benchmarks.md", md.str()}, {"benchmarks.json", rows.dump(2) + "\n"}};
}

}  // namespace antenna
