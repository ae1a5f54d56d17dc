#ifndef ANTENNA_JOBS_MONTECARLO_KIND_H_
#define ANTENNA_JOBS_MONTECARLO_KIND_H_

// Job kind "montecarlo": its problem-file reader, its summary and tables,
// its plots (the pure job is jobs/montecarlo_job.h; the contract is
// jobs/job_kind.h).

#include "jobs/job_kind.h"
#include "jobs/montecarlo_job.h"

namespace antenna {

struct MonteCarloKind {
  using Input = MonteCarloJobInput;
  static constexpr const char* kName = "montecarlo";
  static constexpr bool kUsesModel = true;
  static Input Read(YamlMap& top);
  static JobOutcome Run(const Problem& problem, const Input& input, const RunControl& control);
};

/// The `uncertainty:` section (shared with the robust design): parameters
/// under the same section names as `model:` (mast, antenna, gimbal), each
/// with exactly one of factor: [lo, hi], range: [lo, hi], normal: [mean,
/// std], normal_factor: [mean, std]; sampling, samples, grid_points, seed.
UncertaintySpec ReadUncertainty(YamlMap& top);

}  // namespace antenna

#endif  // ANTENNA_JOBS_MONTECARLO_KIND_H_
