#ifndef ANTENNA_KINDS_MANEUVER_KIND_H_
#define ANTENNA_KINDS_MANEUVER_KIND_H_

// Job kind "maneuver": its problem-file reader, its summary and tables, its
// plots (the pure job is jobs/maneuver_job.h; the contract is kinds/job_kind.h).

#include "jobs/maneuver_job.h"
#include "kinds/job_kind.h"

namespace antenna {

struct ManeuverKind {
  using Input = ManeuverJobInput;
  static constexpr const char* kName = "maneuver";
  static constexpr bool kUsesModel = true;
  static Input Read(YamlMap& top);
  static JobOutcome Run(const Problem& problem, const Input& input, const RunControl& control);
};

}  // namespace antenna

#endif  // ANTENNA_KINDS_MANEUVER_KIND_H_
