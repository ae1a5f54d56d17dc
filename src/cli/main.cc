// antenna: command-line front end. Parsing only; the work is in the library.

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/commands.h"
#include "drivers/mpi_ranks.h"
#include "io/cleanup.h"
#include "io/yaml_reader.h"

namespace {

constexpr const char* kVerbs[] = {"run", "merge", "reproduce", "compare", "golden", "bench"};

constexpr const char* kExitCodes =
    "Exit codes (every command):\n"
    "  0  the job ran and its result is valid\n"
    "  1  internal error (a bug, or the system failed: disk full, gnuplot missing)\n"
    "  2  bad input (problem file, option, output folder); nothing was written\n"
    "  3  the job ran and its result is a failure: summary.json is written with\n"
    "     success: false and its termination, one line on stderr says why\n"
    "     (reproduce, golden: a number outside its tolerance)";

}  // namespace

int main(int argc, char** argv) {
  // Before any other thread: SIGINT/SIGTERM/SIGHUP go to the cleanup thread.
  antenna::CleanupRegistry cleanup;
  antenna::StartSignalCleanup(&cleanup);
  // A reader of stdout or stderr that went away (antenna run ... | head)
  // must not kill a job: a failed write is only a failed write.
  std::signal(SIGPIPE, SIG_IGN);

  CLI::App app{"antenna: vibration-controller design for the Shuttle astro-mast antenna "
               "(Cranfield Report No. 9203)"};
  app.set_version_flag("--version", std::string("antenna ") + ANTENNA_VERSION);
  app.footer(kExitCodes);
  app.require_subcommand(1);

  // An unknown verb is named as such (CLI11 would say "A subcommand is required").
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const char* verb : kVerbs) known = known || std::strcmp(argv[1], verb) == 0;
    if (!known) {
      std::cerr << "antenna: unknown command '" << antenna::Printable(argv[1]) << "' (commands: run, merge, "
                << "reproduce, compare, golden, bench; see antenna --help)\n";
      return antenna::cli::kExitBadInput;
    }
  }

  antenna::cli::RunArguments run_args;
  std::string out_dir, time_limit, shard;
  CLI::App* run = app.add_subcommand("run", "Run the job of one problem file");
  run->add_option("file", run_args.file, "Problem file (YAML)")->required();
  run->add_option("--out", out_dir, "Output folder (default results/<problem name>); replaced as a whole");
  run->add_option("--set", run_args.overrides,
                  "Override a key: path.to.key=value (YAML flow value; repeatable), recorded in the summary")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run->add_option("--time-limit", time_limit,
                  "Wall-clock limit in seconds, in (0, 1e6]: the job ends with termination time_limit (exit 3); "
                  "leave it out for no limit");
  run->add_flag("--quiet", run_args.quiet, "No progress line on stderr, no done line on stdout");
  bool plots = false, no_plots = false;
  run->add_flag("--plots", plots, "Draw the plots even if the problem does not ask for them");
  run->add_flag("--no-plots", no_plots, "Do not draw plots");
  run->add_option("--shard", shard,
                  "K/N: run shard K (0-based) of N of a montecarlo job (for batch arrays; antenna merge puts "
                  "the shards together); N alone takes K from SLURM_ARRAY_TASK_ID; default folder "
                  "results/<problem name>-shards/shard-K-of-N");

  std::vector<std::string> merge_dirs;
  std::string merge_out;
  bool merge_plots = false, merge_no_plots = false;
  CLI::App* merge = app.add_subcommand("merge", "Put the shards of one montecarlo job together (antenna run --shard)");
  merge->add_option("dirs", merge_dirs, "The shards' output folders")->required()->expected(1, -1);
  merge->add_option("--out", merge_out,
                    "Output folder (default results/<problem name>-merged; never one of the shards)");
  merge->add_flag("--plots", merge_plots, "Draw the plots even if the problem does not ask for them");
  merge->add_flag("--no-plots", merge_no_plots, "Do not draw plots");

  std::string problems_dir = "problems/report-1992", reproduce_out;
  CLI::App* reproduce = app.add_subcommand(
      "reproduce", "Run every report problem and compare with the report's printed numbers");
  reproduce->add_option("--problems", problems_dir, "Directory of problem files")->capture_default_str();
  reproduce->add_option("--out", reproduce_out, "Also write each job's folder under DIR/<name>");

  std::string compare_dir, compare_out;
  CLI::App* compare =
      app.add_subcommand("compare", "Run every design problem of a directory and tabulate the designs");
  compare->add_option("dir", compare_dir, "Directory of problem files")->required();
  compare->add_option("--out", compare_out, "Output directory (default results/<dir name>)");

  std::string golden_dir = std::string(ANTENNA_SOURCE_DIR) + "/tests/golden";
  bool golden_update = false;
  CLI::App* golden =
      app.add_subcommand("golden", "Recompute the golden gain vectors and show old and new side by side");
  golden->add_option("--dir", golden_dir, "Directory of golden files")->capture_default_str();
  golden->add_flag("--update", golden_update, "Rewrite the golden files that differ");

  std::string bench_problem, bench_method, bench_out = "results";
  int bench_repeats = 3;
  double bench_time = 10.0;
  CLI::App* bench =
      app.add_subcommand("bench", "Benchmark every design method, solver and integrator on the problems");
  bench->add_option("--problem", bench_problem, "Only problems whose name contains this");
  bench->add_option("--method", bench_method, "Only variants whose 'method solver' contains this");
  bench->add_option("--repeats", bench_repeats, "Repetitions per variant")->capture_default_str();
  bench->add_option("--max-solver-time", bench_time, "Seconds per optimization run")->capture_default_str();
  bench->add_option("--out", bench_out, "Output directory")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "antenna: " << antenna::Printable(e.what(), 200) << " (see antenna --help)\n";
    return antenna::cli::kExitBadInput;
  }
  if (*merge) {
    using antenna::cli::PlotChoice;
    const PlotChoice choice =
        merge_no_plots ? PlotChoice::kNever : (merge_plots ? PlotChoice::kAlways : PlotChoice::kAsProblemSays);
    return antenna::cli::Merge(merge_dirs, merge->count("--out") ? std::optional<std::string>(merge_out) : std::nullopt,
                               choice, &cleanup);
  }
  if (*run) {
    using antenna::cli::PlotChoice;
    run_args.plots = no_plots ? PlotChoice::kNever : (plots ? PlotChoice::kAlways : PlotChoice::kAsProblemSays);
    if (run->count("--out")) run_args.out_dir = out_dir;
    if (run->count("--time-limit")) run_args.time_limit = time_limit;
    if (run->count("--shard")) run_args.shard = shard;
    // Under mpirun every rank runs this; rank 0 writes (drivers/mpi_ranks.h).
    std::unique_ptr<antenna::MpiSession> mpi;
    try {
      mpi = antenna::MpiSession::StartIfLaunched(&argc, &argv);
    } catch (const std::exception& e) {
      std::cerr << "antenna: " << e.what() << "\n";
      return antenna::cli::kExitBadInput;
    }
    if (mpi) run_args.ranks = &mpi->ranks();
    return antenna::cli::Run(run_args, &cleanup);
  }
  if (*reproduce) {
    // Run from the build tree too: fall back to the source tree's problems.
    if (!std::filesystem::exists(problems_dir) && !reproduce->count("--problems")) {
      problems_dir = std::string(ANTENNA_SOURCE_DIR) + "/problems/report-1992";
    }
    return antenna::cli::ReproduceReport(problems_dir, reproduce_out, &cleanup);
  }
  if (*bench) {
    return antenna::cli::BenchCommand(bench_problem, bench_method, bench_repeats, bench_time, bench_out);
  }
  if (*golden) return antenna::cli::GoldenCommand(golden_dir, ANTENNA_SOURCE_DIR, golden_update);
  if (*compare) return antenna::cli::CompareDesignsCommand(compare_dir, compare_out);
  return antenna::cli::kExitBadInput;
}
