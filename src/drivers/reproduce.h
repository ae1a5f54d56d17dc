#ifndef ANTENNA_JOBS_REPRODUCE_H_
#define ANTENNA_JOBS_REPRODUCE_H_

// `antenna reproduce`: runs every problem of a directory and compares each
// number the report prints (the problems' `published` lists) with the
// computed one.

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
/// numbers; the others are validated and skipped. Throws ProblemError
/// for a bad problem file or a published path the summary does not have.
ReproductionReport Reproduce(const std::string& directory);

}  // namespace antenna

#endif  // ANTENNA_JOBS_REPRODUCE_H_
