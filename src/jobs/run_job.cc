#include "jobs/run_job.h"

#include <chrono>
#include <stdexcept>

#include "io/summary_json.h"
#include "io/yaml_reader.h"
#include "jobs/identify_job.h"
#include "jobs/modes_job.h"

namespace antenna {

JobOutput RunProblem(const Problem& problem) {
  const auto start = std::chrono::steady_clock::now();
  JobOutput out;
  try {
    if (problem.kind == JobKind::kIdentify) {
      const IdentifyJobResult r = RunIdentifyJob(problem.identify);
      out.summary = ToJson(r);
      out.files.emplace_back("roots.csv", RootsCsv(r));
      out.files.emplace_back("cantilever.csv", TipCasesCsv(r));
    } else {
      const AntennaModel model(problem.system, problem.variant);
      const ModesJobResult r = RunModesJob(model, problem.pitch_angle_rad, problem.eigen);
      out.summary = ToJson(r);
      out.files.emplace_back("eigenvalues.csv", EigenvaluesCsv(r));
    }
  } catch (const std::invalid_argument& e) {
    ThrowProblemError(problem.file, problem.model_line,
                      problem.kind == JobKind::kModes ? "model" : "identify", e.what());
  }
  out.summary["problem"] = problem.name;
  out.summary["file"] = problem.file;
  out.summary["wall_time_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.files.insert(out.files.begin(), {"summary.json", out.summary.dump(2) + "\n"});
  return out;
}

}  // namespace antenna
