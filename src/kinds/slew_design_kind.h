#ifndef ANTENNA_KINDS_SLEW_DESIGN_KIND_H_
#define ANTENNA_KINDS_SLEW_DESIGN_KIND_H_

// Job kind "slew_design": its problem-file reader, its summary and tables,
// its plots (the pure job is jobs/slew_design_job.h; the contract is
// kinds/job_kind.h).

#include "kinds/job_kind.h"
#include "jobs/slew_design_job.h"

namespace antenna {

struct SlewDesignKind {
  using Input = SlewDesignJobInput;
  static constexpr const char* kName = "slew_design";
  static constexpr bool kUsesModel = true;
  static Input Read(YamlMap& top);
  static JobOutcome Run(const Problem& problem, const Input& input, const RunControl& control);
};

}  // namespace antenna

#endif  // ANTENNA_KINDS_SLEW_DESIGN_KIND_H_
