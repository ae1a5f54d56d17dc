#ifndef ANTENNA_JOBS_SLEW_JOB_H_
#define ANTENNA_JOBS_SLEW_JOB_H_

// Job "slew": a slew on the nonlinear 4-DOF model (sim/slew.h: the
// profile, the clipped damping after it, the time to quiet, the stiffness
// cases), with the damping's gains as the problem file gives them.

#include <optional>

#include "jobs/response_job.h"
#include "sim/slew.h"

namespace antenna {

/// The slew's options and the damping gains as given (slew.damping: units,
/// values); the kind converts them to gains_si with GainsInSi.
struct SlewJobInput : SlewOptions {
  std::optional<Vector8d> gains;
  GainUnits gain_units = GainUnits::kReport;
};

using SlewJobResult = SlewResult;

/// RunSlew on the input's options. Throws std::invalid_argument as RunSlew.
SlewJobResult RunSlewJob(const AntennaModel& model, const SlewJobInput& input);

}  // namespace antenna

#endif  // ANTENNA_JOBS_SLEW_JOB_H_
