#ifndef ANTENNA_JOBS_BENCHMARK_H_
#define ANTENNA_JOBS_BENCHMARK_H_

// The solver-variant benchmark harness (antenna bench): every design method
// and solver on every design problem, every integrator on every maneuver
// problem, R repetitions each, each repetition in a child process so that its
// peak memory is its own.

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/output_files.h"
#include "kinds/problem.h"

namespace antenna {

struct BenchmarkOptions {
  std::vector<std::string> problem_dirs = {"problems/report-1992", "problems/consistent"};
  std::string problem_filter;  ///< substring of the problem name ("" = all)
  std::string method_filter;   ///< substring of "method solver" ("" = all)
  int repeats = 3;             ///< R
  double max_solver_time_s = 10.0;  ///< per optimization run
  /// The maneuver tolerances of the speed target (issue: rtol 1e-10, atol 1e-12).
  double maneuver_rtol = 1e-10, maneuver_atol = 1e-12;

  bool IsValid(std::string* error) const;
};

/// One variant: a problem, changed by `apply` (method, solver, N1, integrator).
struct BenchmarkVariant {
  std::string problem;  ///< problem name
  std::string kind;     ///< design | maneuver
  std::string method;   ///< e.g. eigop N1=10, max_decay, integration
  std::string solver;   ///< e.g. nlopt LN_COBYLA, bulirsch_stoer
  Problem base;
  std::function<void(Problem*)> apply;
};

std::vector<BenchmarkVariant> EnumerateBenchmarkVariants(const BenchmarkOptions& options);

/// Runs one variant `repeats` times (each in a forked child) and returns its
/// row: success, iterations, evaluations, objective figures, the recomputed
/// constraint violation, and the median and spread of the wall time of the
/// successful runs (a failed run is not timed as a success).
nlohmann::json RunBenchmarkVariant(const BenchmarkVariant& variant, int repeats);

/// Runs everything, calling `progress` with one line per variant (with an
/// estimate of the time left).
nlohmann::json RunBenchmarks(const BenchmarkOptions& options,
                             const std::function<void(const std::string&)>& progress);

/// results/benchmarks.md and results/benchmarks.json.
OutputFiles BenchmarkFiles(const nlohmann::json& rows, const BenchmarkOptions& options);

}  // namespace antenna

#endif  // ANTENNA_JOBS_BENCHMARK_H_
