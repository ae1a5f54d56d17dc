#ifndef ANTENNA_KINDS_RESPONSE_KIND_H_
#define ANTENNA_KINDS_RESPONSE_KIND_H_

// Job kind "response": its problem-file reader, its summary and tables, its
// plots (the pure job is jobs/response_job.h; the contract is kinds/job_kind.h).

#include "jobs/response_job.h"
#include "kinds/job_kind.h"

namespace antenna {

struct ResponseKind {
  using Input = ResponseJobInput;
  static constexpr const char* kName = "response";
  static constexpr bool kUsesModel = true;
  static Input Read(YamlMap& top);
  static JobOutcome Run(const Problem& problem, const Input& input, const RunControl& control);
};

}  // namespace antenna

#endif  // ANTENNA_KINDS_RESPONSE_KIND_H_
