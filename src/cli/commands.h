#ifndef ANTENNA_CLI_COMMANDS_H_
#define ANTENNA_CLI_COMMANDS_H_

// The CLI's subcommands: each a thin layer over one library function, and the
// only code that prints. Exit codes: 0 success, 1 a job or check failed,
// 2 bad input.

#include <string>

namespace antenna::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;

/// `antenna run FILE [--out DIR] [--plots|--no-plots]`: RunProblem, then the
/// files into DIR (default results/<problem name>), and the plots if the
/// problem asks for them (plots: true) or `plots` is forced.
enum class PlotChoice { kAsProblemSays, kAlways, kNever };
int Run(const std::string& file, const std::string& out_dir, PlotChoice plots);

/// `antenna reproduce [--problems DIR] [--out DIR]`: Reproduce, then the
/// table; exit 1 if any checked row is outside its tolerance.
int ReproduceReport(const std::string& problems_dir, const std::string& out_dir);

/// `antenna compare DIR [--out DIR2]`: CompareDesigns, then designs.md and
/// designs.json into DIR2 (default results/<last part of DIR>).
int CompareDesignsCommand(const std::string& problems_dir, const std::string& out_dir);

/// `antenna golden [--update]`: CheckGolden over tests/golden, printing old and
/// new vectors side by side; with --update the files are rewritten (fixed
/// entries never). Exit 1 if anything changed and not updated.
int GoldenCommand(const std::string& golden_dir, const std::string& source_dir, bool update);

/// `antenna bench [--problem X] [--method Y] [--repeats R] [--out DIR]`:
/// RunBenchmarks with a progress line per variant, then benchmarks.md/.json.
int BenchCommand(const std::string& problem_filter, const std::string& method_filter, int repeats,
                 double max_solver_time_s, const std::string& out_dir);

}  // namespace antenna::cli

#endif  // ANTENNA_CLI_COMMANDS_H_
