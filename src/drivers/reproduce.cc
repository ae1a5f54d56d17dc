#include "drivers/reproduce.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "io/yaml_reader.h"

namespace antenna {

ReproductionReport Reproduce(const std::string& directory,
                             const std::function<void(const std::vector<Problem>&)>& before_running) {
  const std::vector<std::string> files = ProblemFilesIn(directory);

  // Every file is read before the first job runs: a bad one (or an output
  // folder the caller cannot claim) stops the command before any work.
  ReproductionReport report;
  std::vector<Problem> problems;
  for (const std::string& file : files) {
    Problem problem = LoadProblem(file);
    if (problem.published.empty()) {  // nothing of the report to compare
      report.skipped.push_back(file);
      continue;
    }
    problems.push_back(std::move(problem));
  }
  if (before_running) before_running(problems);
  for (const Problem& problem : problems) {
    const std::string& file = problem.file;
    JobOutput out = RunProblem(problem);
    if (!out.success) {  // a failed job reproduces nothing
      ReproductionRow row;
      row.problem = problem.name;
      row.quantity = "the job's result (" + out.summary.value("termination", std::string()) + ")";
      row.printed = "success";
      row.checked = true;
      row.passed = false;
      row.why = out.failure;
      ++report.failures;
      report.rows.push_back(row);
      report.problems.push_back(file);
      report.outputs.push_back(std::move(out));
      continue;
    }
    for (const PublishedValue& v : problem.published) {
      const nlohmann::json::json_pointer pointer(v.path);
      if (!out.summary.contains(pointer) || !out.summary.at(pointer).is_number()) {
        ThrowProblemError(file, v.line, "published.path",
                          "'" + v.path + "' is not a number in this job's summary");
      }
      ReproductionRow row;
      row.problem = problem.name;
      row.quantity = v.quantity;
      row.printed = v.printed;
      row.report_value = v.value;
      row.computed = out.summary.at(pointer).get<double>();
      row.abs_difference = std::abs(row.computed - row.report_value);
      row.rel_difference =
          row.report_value != 0.0 ? row.abs_difference / std::abs(row.report_value) : 0.0;
      row.tolerance_abs = v.tolerance_abs;
      row.checked = v.checked;
      row.why = v.why;
      row.passed = !row.checked || row.abs_difference <= row.tolerance_abs;
      if (!row.passed) ++report.failures;
      report.rows.push_back(row);
    }
    report.problems.push_back(file);
    report.outputs.push_back(std::move(out));
  }
  return report;
}

}  // namespace antenna
