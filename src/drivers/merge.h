#ifndef ANTENNA_DRIVERS_MERGE_H_
#define ANTENNA_DRIVERS_MERGE_H_

// antenna merge: the shards of one Monte Carlo job (antenna run --shard K/N,
// e.g. a Slurm job array) put together into the output the single-process
// run writes: the same members.csv, statistics and plots; the summary's
// execution records merged_shards (design/robust.md, "Beyond one machine").

#include <stdexcept>
#include <string>
#include <vector>

#include "drivers/run_job.h"

namespace antenna {

/// A merge the input forbids (exit 2): a folder that is not a finished
/// shard, shards of different jobs, of different code (the summaries'
/// tool: name, version, build type; also against the merging tool's) or of
/// different counts, a shard missing or given twice. The message is one line naming the folder.
class MergeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MergedJob {
  JobOutput output;
  std::string problem_name;
  bool plots = false;  ///< the problem's plots: setting
};

/// Reads the shard folders (their summary.json, members.csv and
/// problem.yaml), checks that they are every shard of one job exactly once,
/// and rebuilds the job's output. At most kMaxShards folders.
MergedJob MergeShards(const std::vector<std::string>& dirs);
inline constexpr int kMaxShards = 100000;

/// Makes `out` (a Monte Carlo run with --shard K/N) a shard for antenna
/// merge whatever N: the job records its slice and problem.yaml when N > 1;
/// for --shard 0/1 (the whole job as one shard) they are added here, the
/// slice being every member. Other outputs are left as they are.
void MarkAsShard(JobOutput* out, const Problem& problem, int index, int count);

/// Parses --shard: "K/N" or "N" with K from `slurm_task_id` (null: unset;
/// the SLURM_ARRAY_TASK_ID of a Slurm job array). Returns false with a
/// one-line `error` for a malformed value or K >= N.
bool ParseShard(const std::string& text, const char* slurm_task_id, int* index, int* count, std::string* error);

}  // namespace antenna

#endif  // ANTENNA_DRIVERS_MERGE_H_
