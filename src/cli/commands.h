#ifndef ANTENNA_CLI_COMMANDS_H_
#define ANTENNA_CLI_COMMANDS_H_

// The CLI's subcommands: each a thin layer over one library function, and the
// only code that prints. Exit codes (README, --help), for every verb:
//   0  the job ran and its result is valid
//   1  internal error (a bug, or the system failed: disk full, gnuplot missing)
//   2  bad input: problem file, option, folder; nothing was written
//   3  the job ran and its result is a failure: the summary is written with
//      success: false and a typed termination, one line on stderr says why
//      (reproduce/golden: a number outside its tolerance)

#include <optional>
#include <string>
#include <vector>

namespace antenna {
class CleanupRegistry;
class RankGroup;
}

namespace antenna::cli {

constexpr int kExitOk = 0;
constexpr int kExitInternal = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitFailedResult = 3;

/// `antenna run FILE [--out DIR] [--set K=V]... [--time-limit S] [--quiet]
/// [--plots|--no-plots]`: LoadProblem, RunProblem, then the whole output
/// folder DIR (default results/<problem name>) with the plots if the problem
/// asks for them (plots: true) or `plots` is forced.
enum class PlotChoice { kAsProblemSays, kAlways, kNever };
struct RunArguments {
  std::string file;
  std::optional<std::string> out_dir;
  std::vector<std::string> overrides;
  PlotChoice plots = PlotChoice::kAsProblemSays;
  /// --time-limit as given (none: no limit): seconds, a number in
  /// (0, 1e6]; anything else (0, "", "1h") is bad input.
  std::optional<std::string> time_limit;
  bool quiet = false;
  /// --shard K/N (or N, K from SLURM_ARRAY_TASK_ID); none: the whole job
  /// ("" is bad input).
  std::optional<std::string> shard;
  /// The MPI ranks when started by mpirun (null otherwise): every rank
  /// computes its part, rank 0 alone claims and writes the folder.
  const RankGroup* ranks = nullptr;
};
int Run(const RunArguments& args, CleanupRegistry* cleanup);

/// `antenna merge DIR... [--out DIR] [--plots|--no-plots]`: MergeShards, then
/// the merged folder (default results/<problem name>-merged, beside the
/// single run's results/<problem name>; never one of the shards, nor above
/// or below one).
int Merge(const std::vector<std::string>& dirs, const std::optional<std::string>& out_dir, PlotChoice plots,
          CleanupRegistry* cleanup);

/// `antenna reproduce [--problems DIR] [--out DIR]`: Reproduce, then the
/// table; exit 3 with one stderr line naming the failed rows if any checked
/// row is outside its tolerance.
int ReproduceReport(const std::string& problems_dir, const std::string& out_dir, CleanupRegistry* cleanup);

/// `antenna compare DIR [--out DIR2]`: CompareDesigns, then designs.md and
/// designs.json into DIR2 (default results/<last part of DIR>).
int CompareDesignsCommand(const std::string& problems_dir, const std::string& out_dir);

/// `antenna golden [--update]`: CheckGolden over tests/golden, printing old and
/// new vectors side by side; with --update the files are rewritten (fixed
/// entries never). Exit 3 with one stderr line naming the files if anything
/// changed and was not updated; a malformed golden file is bad input (2).
int GoldenCommand(const std::string& golden_dir, const std::string& source_dir, bool update);

/// `antenna bench [--problem X] [--method Y] [--repeats R] [--out DIR]`:
/// RunBenchmarks with a progress line per variant, then benchmarks.md/.json.
int BenchCommand(const std::string& problem_filter, const std::string& method_filter, int repeats,
                 double max_solver_time_s, const std::string& out_dir);

}  // namespace antenna::cli

#endif  // ANTENNA_CLI_COMMANDS_H_
