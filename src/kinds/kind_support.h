#ifndef ANTENNA_KINDS_KIND_SUPPORT_H_
#define ANTENNA_KINDS_KIND_SUPPORT_H_

// What the job kinds' Run functions share.

#include <string>

#include <nlohmann/json.hpp>

#include "kinds/problem.h"
#include "design/controller.h"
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

/// The outcome of a job a long step of which stopped at the time limit
/// (TimeLimitReached): no result, termination time_limit, the failure
/// naming the limit. `out` keeps its summary (what the job ran with).
void SetTimeLimitEnding(const Problem& problem, const RunControl& control, JobOutcome* out);

/// The loop margins as JSON: a margin without its crossover is absent
/// (python-control reports inf there; JSON has no infinity).
nlohmann::json LoopMarginsJson(const LoopMargins& m);

/// A controller as its state-space system (design/controller.h): structure,
/// states, inputs, outputs, and A, B, C, D as arrays of rows (an empty
/// matrix of r rows is r empty rows), SI units; MATLAB's ss(A, B, C, D).
nlohmann::json ControllerJson(const std::string& structure, const StateSpaceSystem& k);
/// The state feedback u = -k^T z of SI gains as ControllerJson.
nlohmann::json StateFeedbackJson(const Vector8d& gains_si);

/// omega, |L| [dB], phase [deg], Re L, Im L: the Bode and Nyquist table.
std::string LoopResponseCsv(const std::vector<LoopFrequencyPoint>& points);
/// The Bode magnitude and phase and the Nyquist plot of loop.csv.
std::vector<PlotSpec> LoopPlots(const std::string& csv);

}  // namespace antenna

#endif  // ANTENNA_KINDS_KIND_SUPPORT_H_
