#include "cli/commands.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "io/cleanup.h"
#include "io/output_files.h"
#include "io/output_folder.h"
#include "io/plots.h"
#include "kinds/problem.h"
#include "io/yaml_reader.h"
#include "drivers/benchmark.h"
#include "drivers/compare_designs.h"
#include "drivers/golden.h"
#include "drivers/merge.h"
#include "drivers/reproduce.h"
#include "drivers/run_job.h"

namespace antenna::cli {
namespace {

std::string Format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// Runs a command body and maps its exceptions to the exit codes: a bad
// problem file or folder is one line and exit 2, anything else is an
// internal error "WHAT: internal error: reason", 1.
int Guarded(const std::string& what, const std::function<int()>& body) {
  try {
    return body();
  } catch (const ProblemError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const OutputFolderError& e) {
    std::cerr << Printable(e.what(), 400) << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << what << ": internal error: " << Printable(e.what(), 400) << "\n";
    return kExitInternal;
  }
}

// --time-limit: seconds in (0, 1e6]; "", 0, "1h" are bad input.
double ParseTimeLimit(const std::string& text) {
  char* end = nullptr;
  const double v = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !(v > 0.0 && v <= 1e6)) {
    throw OutputFolderError("--time-limit: '" + Printable(text) +
                            "' is not a number of seconds in (0, 1e6]; leave the option out for no limit");
  }
  return v;
}

// A folder a command writes its files into (compare, bench): absent (made
// when the files are written) or a folder; checked before the work starts.
void RequireWritableDirectory(const std::string& dir, const std::string& option) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw OutputFolderError(option + ": the output folder must not be empty");
  std::error_code ec;
  for (fs::path p = fs::absolute(dir, ec); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec)) {
        throw OutputFolderError(option + " " + Printable(dir, 200) + ": " + Printable(p.string(), 200) +
                                " is not a folder; nothing written");
      }
      if (::access(p.c_str(), W_OK | X_OK) != 0) {
        throw OutputFolderError(option + " " + Printable(dir, 200) + ": " + Printable(p.string(), 200) +
                                " is not writable; nothing written");
      }
      return;
    }
    if (p == p.root_path()) return;
  }
}

std::string Pad(const std::string& s, size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

}  // namespace

// A test hook (tests/job_layer_reliability_test.cc, tests/job_layer_test.cc):
// with ANTENNA_TEST_CLOCK_STEP_S=S in the environment, the job's clock (its
// --time-limit and progress lines, not the wall_time_s it reports) starts at
// 0 and moves S seconds at each reading, so --time-limit L is reached at the
// ceil(L / S)-th reading whatever the machine's speed. Not for users.
static RunControl TestClockFromEnvironment() {
  const char* step = std::getenv("ANTENNA_TEST_CLOCK_STEP_S");
  if (!step) return RunControl();
  char* end = nullptr;
  const double s = std::strtod(step, &end);
  if (end == step || *end != '\0' || !(s > 0.0) || !std::isfinite(s)) {
    throw OutputFolderError(std::string("ANTENNA_TEST_CLOCK_STEP_S: '") + step + "' is not a number of seconds > 0");
  }
  auto readings = std::make_shared<std::atomic<long long>>(0);
  return RunControl([readings, s] {
    const long long n = readings->fetch_add(1);
    return RunControl::Clock::time_point(
        std::chrono::duration_cast<RunControl::Clock::duration>(std::chrono::duration<double>(s * n)));
  });
}

int Run(const RunArguments& args, CleanupRegistry* cleanup) {
  return Guarded(Printable(args.file, 200), [&] {
    if (args.out_dir && args.out_dir->empty()) {
      throw OutputFolderError("--out: the output folder must not be empty");
    }
    const double time_limit_s = args.time_limit ? ParseTimeLimit(*args.time_limit) : 0.0;
    JobDistribution distribution;
    if (args.shard) {
      std::string error;
      if (args.shard->empty()) throw OutputFolderError("--shard: empty; give K/N (or N with SLURM_ARRAY_TASK_ID)");
      if (!ParseShard(*args.shard, std::getenv("SLURM_ARRAY_TASK_ID"), &distribution.shard_index,
                      &distribution.shard_count, &error)) {
        throw OutputFolderError("--shard: " + error);
      }
    }
    distribution.ranks = args.ranks;
    const bool root = !args.ranks || args.ranks->rank() == 0;
    const Problem problem = LoadProblem(args.file, args.overrides);
    // --shard K/N is a shard for every N, 1 included: its own folder, its
    // summary's shard, antenna merge's input.
    const bool sharded = args.shard.has_value();
    if ((sharded || distribution.distributed()) && problem.kind() != "montecarlo") {
      throw OutputFolderError(std::string(sharded ? "--shard" : "mpirun") +
                              ": only montecarlo jobs divide their members; run a " + problem.kind() +
                              " job as one process");
    }
    // Defaults: results/<name> for a whole run; a shard's beside it,
    // results/<name>-shards/shard-K-of-N (never inside the whole run's
    // folder, which its next run replaces whole).
    std::string dir = args.out_dir ? *args.out_dir : (std::filesystem::path("results") / problem.name).string();
    if (!args.out_dir && sharded) {
      dir = (std::filesystem::path("results") / (problem.name + "-shards") /
             ("shard-" + std::to_string(distribution.shard_index) + "-of-" + std::to_string(distribution.shard_count)))
                .string();
    }
    // Claimed before the job runs (a busy folder fails at once), by rank 0 only.
    std::optional<OutputFolder> folder;
    if (root) folder.emplace(dir, cleanup);
    RunControl control = TestClockFromEnvironment();
    control.set_time_limit_s(time_limit_s);
    control.set_distribution(distribution);
    if (!args.quiet && root) {
      const std::string name = problem.name;
      control.set_progress([name](const std::string& line) { std::cerr << name << ": " << line << std::endl; });
    }
    JobOutput out = RunProblem(problem, control);
    if (!out.write || !folder) return kExitOk;  // an MPI rank other than 0: rank 0 reports
    if (sharded) MarkAsShard(&out, problem, distribution.shard_index, distribution.shard_count);
    const bool want_plots =
        args.plots == PlotChoice::kAlways || (args.plots == PlotChoice::kAsProblemSays && problem.plots);
    WriteJobOutput(&out, problem.name, want_plots, &*folder, control.RemainingS());
    const std::string plots =
        want_plots && !out.plots.empty() ? ", " + std::to_string(out.plots.size()) + " plots as PNG and SVG" : "";
    if (!out.success) {
      std::cerr << problem.name << ": " << problem.kind() << " job failed: " << out.failure << " (summary in "
                << folder->dir() << "/summary.json)\n";
      return kExitFailedResult;
    }
    if (!args.quiet) {
      std::cout << problem.name << ": " << problem.kind() << " job done in "
                << Format("%.3g", out.summary.value("wall_time_s", 0.0)) << " s, wrote " << folder->dir()
                << "/summary.json" << plots << "\n";
    }
    return kExitOk;
  });
}

int Merge(const std::vector<std::string>& dirs, const std::optional<std::string>& out_dir, PlotChoice plots,
          CleanupRegistry* cleanup) {
  return Guarded("merge", [&] {
    if (out_dir && out_dir->empty()) throw OutputFolderError("--out: the output folder must not be empty");
    MergedJob merged;
    try {
      merged = MergeShards(dirs);
    } catch (const MergeError& e) {
      throw OutputFolderError(e.what());
    }
    const std::string dir =
        out_dir ? *out_dir : (std::filesystem::path("results") / (merged.problem_name + "-merged")).string();
    OutputFolder folder(dir, cleanup, dirs);
    const bool want_plots = plots == PlotChoice::kAlways || (plots == PlotChoice::kAsProblemSays && merged.plots);
    WriteJobOutput(&merged.output, merged.problem_name, want_plots, &folder);
    if (!merged.output.success) {
      std::cerr << merged.problem_name << ": merged montecarlo job failed: " << merged.output.failure
                << " (summary in " << folder.dir() << "/summary.json)\n";
      return kExitFailedResult;
    }
    std::cout << merged.problem_name << ": merged " << dirs.size() << " shards, wrote " << folder.dir()
              << "/summary.json\n";
    return kExitOk;
  });
}

int ReproduceReport(const std::string& problems_dir, const std::string& out_dir, CleanupRegistry* cleanup) {
  ReproductionReport report;
  const int status = Guarded("reproduce", [&] {
    // --out: every problem's folder is claimed before the first job runs
    // (one that cannot be used, a user's folder say, is exit 2 with nothing
    // written), then each is written when all have run.
    // Claims end in the reverse order (a later one may hold a lock file in
    // a parent folder an earlier one made and removes).
    struct Claims {
      std::vector<std::unique_ptr<OutputFolder>> folders;
      ~Claims() {
        while (!folders.empty()) folders.pop_back();
      }
    } claims;
    const auto claim = [&](const std::vector<Problem>& problems) {
      if (out_dir.empty()) return;
      std::map<std::string, std::string> file_of;
      for (const Problem& problem : problems) {
        const auto [it, fresh] = file_of.emplace(problem.name, problem.file);
        if (!fresh) {
          throw OutputFolderError("--out " + Printable(out_dir, 100) + ": two problems name " + problem.name + " (" +
                                  Printable(it->second, 100) + ", " + Printable(problem.file, 100) +
                                  "); nothing written");
        }
      }
      for (const Problem& problem : problems) {
        claims.folders.push_back(
            std::make_unique<OutputFolder>((std::filesystem::path(out_dir) / problem.name).string(), cleanup));
      }
    };
    report = Reproduce(problems_dir, claim);
    for (size_t i = 0; i < claims.folders.size() && i < report.outputs.size(); ++i) {
      JobOutput& out = report.outputs[i];
      WriteJobOutput(&out, out.summary.value("problem", "problem"), false, claims.folders[i].get());
    }
    return kExitOk;
  });
  if (status != kExitOk) return status;

  std::ostringstream os;
  os << Pad("quantity", 68) << Pad("report", 12) << Pad("computed", 14) << Pad("rel.diff", 10)
     << Pad("tolerance", 11) << "status\n";
  std::string problem;
  int checked = 0, info = 0;
  double worst_rel = 0.0;
  std::string worst_quantity;
  for (const ReproductionRow& row : report.rows) {
    if (row.problem != problem) {
      problem = row.problem;
      os << "-- " << problem << "\n";
    }
    const std::string rel =
        row.report_value != 0.0 ? Format("%.2e", row.rel_difference) : "(abs)";
    const std::string tol = row.checked ? "±" + Format("%.1e", row.tolerance_abs) : "-";
    const std::string status = !row.checked ? "info" : (row.passed ? "ok" : "FAIL");
    os << Pad(row.quantity, 68) << Pad(row.printed, 12) << Pad(Format("%.6g", row.computed), 14)
       << Pad(rel, 10) << Pad(tol, 11) << status << "\n";
    if (!row.checked && !row.why.empty()) os << "    note: " << row.why << "\n";
    if (row.checked) {
      ++checked;
      if (row.report_value != 0.0 && row.rel_difference > worst_rel) {
        worst_rel = row.rel_difference;
        worst_quantity = row.problem + ": " + row.quantity;
      }
    } else {
      ++info;
    }
  }
  os << "\n" << report.problems.size() << " problems, " << checked << " checked rows, " << info
     << " information rows; " << report.failures << " outside tolerance.";
  if (!report.skipped.empty()) {
    os << " (" << report.skipped.size() << " problems without published numbers not run)";
  }
  os << "\n";
  if (!worst_quantity.empty()) {
    os << "Worst relative difference of a checked row: " << Format("%.2e", worst_rel) << " ("
       << worst_quantity << ")\n";
  }
  os << (report.AllPassed() ? "REPRODUCED" : "NOT REPRODUCED") << "\n";
  std::cout << os.str();
  if (report.AllPassed()) return kExitOk;
  std::string failed;
  int shown = 0;
  for (const ReproductionRow& row : report.rows) {
    if (!row.checked || row.passed) continue;
    if (++shown <= 3) failed += (failed.empty() ? "" : "; ") + row.problem + ": " + row.quantity;
  }
  std::cerr << "reproduce: " << report.failures << " checked row(s) outside tolerance: " << Printable(failed, 300)
            << (shown > 3 ? "; ..." : "") << "\n";
  return kExitFailedResult;
}

int CompareDesignsCommand(const std::string& problems_dir, const std::string& out_dir) {
  return Guarded("compare", [&] {
    const std::string name = std::filesystem::path(problems_dir).filename().string();
    const std::string dir =
        out_dir.empty() ? (std::filesystem::path("results") / name).string() : out_dir;
    RequireWritableDirectory(dir, "--out");  // before minutes of designs
    const nlohmann::json rows = CompareDesigns(problems_dir);
    const OutputFiles files = DesignComparisonFiles(rows, "Gain designs: " + name);
    WriteOutputFiles(dir, files);
    std::cout << files.front().second << "\nwrote " << dir << "/designs.md and designs.json\n";
    return kExitOk;
  });
}

int GoldenCommand(const std::string& golden_dir, const std::string& source_dir, bool update) {
  return Guarded("golden", [&] {
    int changed = 0, fixed_changed = 0;
    std::string changed_files, fixed_files;
    for (const GoldenComparison& c : CheckGolden(golden_dir, source_dir)) {
      std::cout << c.Table() << "\n";
      if (c.passed) continue;
      ++changed;
      const std::string name = std::filesystem::path(c.file).filename().string();
      changed_files += (changed_files.empty() ? "" : ", ") + name;
      if (c.fixed) {  // the report's printed vector: never rewritten
        ++fixed_changed;
        fixed_files += (fixed_files.empty() ? "" : ", ") + name;
      } else if (update) {
        WriteFileAtomically(c.file, c.updated.dump(2) + "\n");
        std::cout << "  updated " << c.file << "\n\n";
      }
    }
    std::cout << changed << " golden file(s) differ" << (update ? " (non-fixed ones rewritten)" : "")
              << "\n";
    if (changed == 0 || (update && fixed_changed == 0)) return kExitOk;
    if (update) {
      std::cerr << "golden: " << fixed_changed << " fixed golden file(s) outside tolerance, not rewritten: "
                << Printable(fixed_files, 300) << "\n";
    } else {
      std::cerr << "golden: " << changed << " golden file(s) outside tolerance: " << Printable(changed_files, 300)
                << " (antenna golden --update rewrites them)\n";
    }
    return kExitFailedResult;
  });
}

int BenchCommand(const std::string& problem_filter, const std::string& method_filter, int repeats,
                 double max_solver_time_s, const std::string& out_dir) {
  return Guarded("bench", [&] {
    BenchmarkOptions o;
    o.problem_filter = problem_filter;
    o.method_filter = method_filter;
    o.repeats = repeats;
    o.max_solver_time_s = max_solver_time_s;
    std::string error;
    if (!o.IsValid(&error)) {
      std::cerr << "bench: " << error << "\n";
      return kExitBadInput;
    }
    RequireWritableDirectory(out_dir, "--out");
    const nlohmann::json rows =
        RunBenchmarks(o, [](const std::string& line) { std::cout << line << std::endl; });
    WriteOutputFiles(out_dir, BenchmarkFiles(rows, o));
    std::cout << "wrote " << out_dir << "/benchmarks.md and benchmarks.json\n";
    return kExitOk;
  });
}

}  // namespace antenna::cli
