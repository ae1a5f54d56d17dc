// antenna: command-line front end. Parsing only; the work is in the library.

#include <CLI/CLI.hpp>

#include <filesystem>

#include "cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"antenna: vibration-controller design for the Shuttle astro-mast antenna "
               "(Cranfield Report No. 9203)"};
  app.require_subcommand(1);

  std::string file, out_dir;
  CLI::App* run = app.add_subcommand("run", "Run the job of one problem file");
  run->add_option("file", file, "Problem file (YAML)")->required();
  run->add_option("--out", out_dir, "Output directory (default results/<problem name>)");
  bool plots = false, no_plots = false;
  run->add_flag("--plots", plots, "Draw the plots even if the problem does not ask for them");
  run->add_flag("--no-plots", no_plots, "Do not draw plots");

  std::string problems_dir = "problems/report-1992", reproduce_out;
  CLI::App* reproduce = app.add_subcommand(
      "reproduce", "Run every report problem and compare with the report's printed numbers");
  reproduce->add_option("--problems", problems_dir, "Directory of problem files")
      ->capture_default_str();
  reproduce->add_option("--out", reproduce_out, "Also write each job's files under DIR/<name>");

  std::string compare_dir, compare_out;
  CLI::App* compare = app.add_subcommand(
      "compare", "Run every design problem of a directory and tabulate the designs");
  compare->add_option("dir", compare_dir, "Directory of problem files")->required();
  compare->add_option("--out", compare_out, "Output directory (default results/<dir name>)");

  std::string golden_dir = std::string(ANTENNA_SOURCE_DIR) + "/tests/golden";
  bool golden_update = false;
  CLI::App* golden = app.add_subcommand(
      "golden", "Recompute the golden gain vectors and show old and new side by side");
  golden->add_option("--dir", golden_dir, "Directory of golden files")->capture_default_str();
  golden->add_flag("--update", golden_update, "Rewrite the golden files that differ");

  std::string bench_problem, bench_method, bench_out = "results";
  int bench_repeats = 3;
  double bench_time = 10.0;
  CLI::App* bench = app.add_subcommand(
      "bench", "Benchmark every design method, solver and integrator on the problems");
  bench->add_option("--problem", bench_problem, "Only problems whose name contains this");
  bench->add_option("--method", bench_method, "Only variants whose 'method solver' contains this");
  bench->add_option("--repeats", bench_repeats, "Repetitions per variant")->capture_default_str();
  bench->add_option("--max-solver-time", bench_time, "Seconds per optimization run")->capture_default_str();
  bench->add_option("--out", bench_out, "Output directory")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : antenna::cli::kExitBadInput;
  }
  if (*run) {
    using antenna::cli::PlotChoice;
    const PlotChoice choice =
        no_plots ? PlotChoice::kNever : (plots ? PlotChoice::kAlways : PlotChoice::kAsProblemSays);
    return antenna::cli::Run(file, out_dir, choice);
  }
  if (*reproduce) {
    // Run from the build tree too: fall back to the source tree's problems.
    if (!std::filesystem::exists(problems_dir) && !reproduce->count("--problems")) {
      problems_dir = std::string(ANTENNA_SOURCE_DIR) + "/problems/report-1992";
    }
    return antenna::cli::ReproduceReport(problems_dir, reproduce_out);
  }
  if (*bench) {
    return antenna::cli::BenchCommand(bench_problem, bench_method, bench_repeats, bench_time, bench_out);
  }
  if (*golden) {
    return antenna::cli::GoldenCommand(golden_dir, ANTENNA_SOURCE_DIR, golden_update);
  }
  if (*compare) return antenna::cli::CompareDesignsCommand(compare_dir, compare_out);
  return antenna::cli::kExitBadInput;
}
