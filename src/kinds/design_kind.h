#ifndef ANTENNA_KINDS_DESIGN_KIND_H_
#define ANTENNA_KINDS_DESIGN_KIND_H_

// Job kind "design": its problem-file reader, its summary and tables, its
// plots (the pure job is jobs/design_job.h; the contract is kinds/job_kind.h).

#include "jobs/design_job.h"
#include "kinds/job_kind.h"

namespace antenna {

struct DesignKind {
  using Input = DesignJobInput;
  static constexpr const char* kName = "design";
  static constexpr bool kUsesModel = true;
  static Input Read(YamlMap& top);
  static JobOutcome Run(const Problem& problem, const Input& input, const RunControl& control);
};

}  // namespace antenna

#endif  // ANTENNA_KINDS_DESIGN_KIND_H_
