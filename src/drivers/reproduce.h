#ifndef ANTENNA_JOBS_REPRODUCE_H_
#define ANTENNA_JOBS_REPRODUCE_H_

// `antenna reproduce`: runs every problem of a directory and compares each
// number the report prints (the problems' `published` lists) with the
// computed one.

#include <functional>
#include <string>
#include <vector>

#include "drivers/run_job.h"

namespace antenna {

struct ReproductionRow {
  std::string problem;
  std::string quantity;
  std::string printed;        ///< the report's value as printed
  double report_value = 0.0;
  double computed = 0.0;
  double abs_difference = 0.0;
  double rel_difference = 0.0;  ///< |computed - report| / |report|; 0 if report is 0
  double tolerance_abs = 0.0;
  bool checked = true;        ///< false: information row
  bool passed = true;
  std::string why;
};

struct ReproductionReport {
  std::vector<ReproductionRow> rows;
  std::vector<std::string> problems;   ///< files run, in order
  std::vector<std::string> skipped;    ///< files without published numbers (not run)
  std::vector<JobOutput> outputs;      ///< one per problem
  int failures = 0;
  bool AllPassed() const { return failures == 0; }
};

/// Runs every *.yaml under `directory` (sorted by name) that lists published
/// numbers; the others are validated and skipped. Every file is read and
/// validated before the first job runs; `before_running` (if given) then
/// sees the problems that will run, in order, and may throw to stop before
/// any work (antenna reproduce --out claims their output folders there).
/// Throws ProblemError for a bad problem file or a published path the
/// summary does not have.
ReproductionReport Reproduce(const std::string& directory,
                             const std::function<void(const std::vector<Problem>&)>& before_running = {});

}  // namespace antenna

#endif  // ANTENNA_JOBS_REPRODUCE_H_
