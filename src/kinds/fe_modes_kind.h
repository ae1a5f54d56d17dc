#ifndef ANTENNA_KINDS_FE_MODES_KIND_H_
#define ANTENNA_KINDS_FE_MODES_KIND_H_

// Job kind "fe_modes": its problem-file reader, its summary and tables, its
// plots (the pure job is jobs/fe_modes_job.h; the contract is kinds/job_kind.h).

#include "jobs/fe_modes_job.h"
#include "kinds/job_kind.h"

namespace antenna {

struct FeModesKind {
  using Input = FeModesJobInput;
  static constexpr const char* kName = "fe_modes";
  static constexpr bool kUsesModel = true;
  static Input Read(YamlMap& top);
  static JobOutcome Run(const Problem& problem, const Input& input, const RunControl& control);
};

}  // namespace antenna

#endif  // ANTENNA_KINDS_FE_MODES_KIND_H_
