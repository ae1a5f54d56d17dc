#ifndef ANTENNA_JOBS_SLEW_DESIGN_JOB_H_
#define ANTENNA_JOBS_SLEW_DESIGN_JOB_H_

// Job "slew_design": the shortest symmetric multi-switch slew after which
// the dish is quiet (design/slew_design.h), then the best profile simulated
// over the whole horizon as a slew job would (time to quiet, residual
// energy, peak torque, and the stiffness cases of slew.stiffness_scalings).

#include <optional>
#include <string>

#include "design/slew_design.h"
#include "jobs/slew_job.h"

namespace antenna {

struct SlewDesignJobInput {
  SlewJobInput slew;            ///< slew: (no profile: the design finds it)
  SlewDesignOptions design;     ///< design:
  bool IsValid(std::string* error) const;
};

struct SlewDesignJobResult {
  SlewDesignResult design;
  /// The best start's profile as a slew job; if no start converged, the
  /// least-error start's (absent if none could be evaluated).
  std::optional<SlewJobInput> best_input;
  std::optional<SlewJobResult> verification;
  int verified_start = -1;
  bool converged = false;  ///< the verified start met the design constraint
  double wall_time_s = 0.0;
};

/// Throws std::invalid_argument for input that fails IsValid.
SlewDesignJobResult RunSlewDesignJob(const AntennaModel& model, const SlewDesignJobInput& input);

}  // namespace antenna

#endif  // ANTENNA_JOBS_SLEW_DESIGN_JOB_H_
