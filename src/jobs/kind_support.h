#ifndef ANTENNA_JOBS_KIND_SUPPORT_H_
#define ANTENNA_JOBS_KIND_SUPPORT_H_

// What the job kinds' Run functions share.

#include <string>

#include "io/problem.h"
#include "model/antenna_model.h"

namespace antenna {

/// The problem's model, checked where the job will use it: the mass matrix
/// at `pitch_angle_rad` must be positive definite with a condition number
/// below 1e12 (beyond that the model's numbers are rounding noise).
/// Throws JobInputError at the `model` key otherwise.
AntennaModel MakeModel(const Problem& problem, double pitch_angle_rad);

/// The outcome of a job whose result is one integration: its termination,
/// and a failure unless it completed ("WHAT ended with max_steps: ...").
void SetIntegrationEnding(const IntegrationResult& integration, const std::string& what, JobOutcome* out);

}  // namespace antenna

#endif  // ANTENNA_JOBS_KIND_SUPPORT_H_
