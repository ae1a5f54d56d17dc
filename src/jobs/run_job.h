#ifndef ANTENNA_JOBS_RUN_JOB_H_
#define ANTENNA_JOBS_RUN_JOB_H_

// Runs the job of a problem file: problem -> model -> job -> summary.

#include <nlohmann/json.hpp>

#include "io/output_files.h"
#include "io/problem.h"

namespace antenna {

struct JobOutput {
  nlohmann::json summary;  ///< what summary.json holds
  OutputFiles files;       ///< summary.json and the CSV tables
  /// Time-history CSV the standard plots are drawn from ("" if none).
  std::string plot_csv;
};

/// Runs `problem`'s job. A model that the job cannot use (for example a mass
/// matrix that is not positive definite) is a ProblemError naming the
/// problem's model section; nothing is written here.
JobOutput RunProblem(const Problem& problem);

}  // namespace antenna

#endif  // ANTENNA_JOBS_RUN_JOB_H_
