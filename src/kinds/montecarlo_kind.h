#ifndef ANTENNA_KINDS_MONTECARLO_KIND_H_
#define ANTENNA_KINDS_MONTECARLO_KIND_H_

// Job kind "montecarlo": its problem-file reader, its summary and tables,
// its plots (the pure job is jobs/montecarlo_job.h; the contract is
// kinds/job_kind.h).

#include <cstdint>

#include "kinds/job_kind.h"
#include "jobs/montecarlo_job.h"

namespace antenna {

struct MonteCarloKind {
  using Input = MonteCarloJobInput;
  static constexpr const char* kName = "montecarlo";
  static constexpr bool kUsesModel = true;
  static Input Read(YamlMap& top);
  static JobOutcome Run(const Problem& problem, const Input& input, const RunControl& control);
};

/// How a Monte Carlo's members were divided (the summary's execution and
/// shard fields).
struct MonteCarloExecution {
  int ranks = 1;
  int shard_index = 0, shard_count = 1;
  std::int64_t first_member = 0, end_member = 0;  ///< the shard's slice
  int merged_shards = 0;                          ///< antenna merge: the shards put together
};

/// The summary, tables and plots of a Monte Carlo result (a run, a shard,
/// an MPI root or a merge: one writer).
JobOutcome MonteCarloOutcome(const Problem& problem, const MonteCarloJobInput& input, const MonteCarloJobResult& result,
                             const MonteCarloExecution& execution);

/// The `uncertainty:` section (shared with the robust design): parameters
/// under the same section names as `model:` (mast, antenna, gimbal), each
/// with exactly one of factor: [lo, hi], range: [lo, hi], normal: [mean,
/// std], normal_factor: [mean, std]; sampling, samples, grid_points, seed.
UncertaintySpec ReadUncertainty(YamlMap& top);

}  // namespace antenna

#endif  // ANTENNA_KINDS_MONTECARLO_KIND_H_
