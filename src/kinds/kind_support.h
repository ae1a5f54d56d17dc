#ifndef ANTENNA_KINDS_KIND_SUPPORT_H_
#define ANTENNA_KINDS_KIND_SUPPORT_H_

// What the job kinds' Run functions share.

#include <string>

#include <nlohmann/json.hpp>

#include "kinds/problem.h"
#include "robust/loop_margins.h"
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

/// The loop margins as JSON: a margin without its crossover is absent
/// (python-control reports inf there; JSON has no infinity).
nlohmann::json LoopMarginsJson(const LoopMargins& m);

/// omega, |L| [dB], phase [deg], Re L, Im L: the Bode and Nyquist table.
std::string LoopResponseCsv(const std::vector<LoopFrequencyPoint>& points);
/// The Bode magnitude and phase and the Nyquist plot of loop.csv.
std::vector<PlotSpec> LoopPlots(const std::string& csv);

}  // namespace antenna

#endif  // ANTENNA_KINDS_KIND_SUPPORT_H_
