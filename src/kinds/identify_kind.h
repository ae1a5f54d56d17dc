#ifndef ANTENNA_KINDS_IDENTIFY_KIND_H_
#define ANTENNA_KINDS_IDENTIFY_KIND_H_

// Job kind "identify": its problem-file reader, its summary and tables, its
// plots (the pure job is jobs/identify_job.h; the contract is kinds/job_kind.h).

#include "jobs/identify_job.h"
#include "kinds/job_kind.h"

namespace antenna {

struct IdentifyKind {
  using Input = IdentifyJobInput;
  static constexpr const char* kName = "identify";
  static constexpr bool kUsesModel = false;
  static Input Read(YamlMap& top);
  static JobOutcome Run(const Problem& problem, const Input& input, const RunControl& control);
};

}  // namespace antenna

#endif  // ANTENNA_KINDS_IDENTIFY_KIND_H_
