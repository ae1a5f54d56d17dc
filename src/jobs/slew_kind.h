#ifndef ANTENNA_JOBS_SLEW_KIND_H_
#define ANTENNA_JOBS_SLEW_KIND_H_

// Job kind "slew": its problem-file reader, its summary and tables, its plots
// (the pure job is jobs/slew_job.h; the contract is jobs/job_kind.h).

#include "jobs/job_kind.h"
#include "jobs/slew_job.h"

namespace antenna {

struct SlewKind {
  using Input = SlewJobInput;
  static constexpr const char* kName = "slew";
  static constexpr bool kUsesModel = true;
  static Input Read(YamlMap& top);
  static JobOutcome Run(const Problem& problem, const Input& input, const RunControl& control);
};

}  // namespace antenna

#endif  // ANTENNA_JOBS_SLEW_KIND_H_
