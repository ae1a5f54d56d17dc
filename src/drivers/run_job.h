#ifndef ANTENNA_DRIVERS_RUN_JOB_H_
#define ANTENNA_DRIVERS_RUN_JOB_H_

// Runs the job of a problem file: problem -> model -> job -> summary, and
// writes a job's output folder as a whole (drivers touch files; jobs do not).

#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/run_control.h"
#include "io/output_files.h"
#include "io/output_folder.h"
#include "io/plots.h"
#include "kinds/problem.h"

namespace antenna {

struct JobOutput {
  nlohmann::json summary;  ///< what summary.json holds
  OutputFiles files;       ///< summary.json and the CSV tables
  std::string plot_csv;    ///< the table the plots are drawn from ("" none)
  std::vector<PlotSpec> plots;
  bool success = true;     ///< summary's `success`
  std::string failure;     ///< one line, when not a success
  bool write = true;       ///< false: an MPI rank other than 0 (JobOutcome::write)
};

/// Runs `problem`'s job through its kind (std::visit over Problem::input).
/// The summary gets the common fields: problem, file, kind, success,
/// termination, overrides (if any), wall_time_s. A value the job cannot use
/// is a ProblemError at its key's line; a summary with a non-finite number
/// is an internal error (std::logic_error), never written.
JobOutput RunProblem(const Problem& problem, const RunControl& control = RunControl());

/// The JobOutput of `outcome` with the common fields (RunProblem's second
/// half; antenna merge uses it for the merged job).
JobOutput FinishJobOutput(const Problem& problem, JobOutcome outcome, double wall_time_s);

/// Writes `out` (files and, if `plots`, its diagrams) into `folder`'s
/// staging directory and commits it: the folder appears whole or not at all.
/// If the plots are not done within `time_left_s` seconds, gnuplot is
/// killed and `out` becomes a failure with termination time_limit (the
/// folder is committed without plots).
void WriteJobOutput(JobOutput* out, const std::string& title, bool plots, OutputFolder* folder,
                    double time_left_s = std::numeric_limits<double>::infinity());

}  // namespace antenna

#endif  // ANTENNA_DRIVERS_RUN_JOB_H_
