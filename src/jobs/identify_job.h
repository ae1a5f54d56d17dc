#ifndef ANTENNA_JOBS_IDENTIFY_JOB_H_
#define ANTENNA_JOBS_IDENTIFY_JOB_H_

// Job "identify": the cantilever idealisation of section 2.2 and the
// double-pendulum identification of section 2.3.

#include <optional>
#include <string>
#include <vector>

#include "model/cantilever.h"
#include "model/mast_identification.h"
#include "model/parameters.h"

namespace antenna {

struct IdentifyJobInput {
  MastDataParameters data;
  /// Targets of the identification. Unset: the cantilever's computed
  /// frequencies (with tip mass and inertia) and crossover point.
  std::optional<MastIdentificationTargets> targets;
  /// The fixed mast data (m, M0, L0). Unset: derived from `data` (2.1-2.12).
  std::optional<MastModelData> mast;
  MastIdentificationOptions options;

  /// Errors name the key below the problem file's `identify:` section.
  bool IsValid(std::string* error) const;
};

struct IdentifyJobResult {
  MastIdealization idealization;
  std::vector<TipCase> cases;          ///< the table of section 2.2
  double crossover_bare_x_over_L = 0;  ///< second mode, no tip load
  double crossover_x_over_L = 0;       ///< second mode, with M0 and Ip
  MastModelData mast;                  ///< fixed data the identification used
  MastIdentificationTargets targets;   ///< targets it matched
  MastIdentificationSummary identification;
};

IdentifyJobResult RunIdentifyJob(const IdentifyJobInput& input);

}  // namespace antenna

#endif  // ANTENNA_JOBS_IDENTIFY_JOB_H_
