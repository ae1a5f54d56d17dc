#include "drivers/run_job.h"

#include <chrono>
#include <stdexcept>

#include "io/json_format.h"
#include "io/yaml_reader.h"

namespace antenna {

JobOutput RunProblem(const Problem& problem, const RunControl& control) {
  const auto start = std::chrono::steady_clock::now();
  JobOutcome outcome;
  try {
    outcome = std::visit(
        [&](const auto& input) {
          using Input = std::decay_t<decltype(input)>;
          return RunKindOf<Input>(problem, input, control);
        },
        problem.input);
  } catch (const JobInputError& e) {
    problem.Fail(e.key(), e.what());
  }
  return FinishJobOutput(problem, std::move(outcome),
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

JobOutput FinishJobOutput(const Problem& problem, JobOutcome outcome, double wall_time_s) {
  JobOutput out;
  out.write = outcome.write;
  if (!outcome.write) return out;
  out.summary = nlohmann::json::object();
  out.summary["problem"] = problem.name;
  out.summary["file"] = Printable(problem.file, 400);
  out.summary["kind"] = problem.kind();
  out.summary["success"] = outcome.success;
  out.summary["termination"] = outcome.termination;
  if (!outcome.success) out.summary["failure"] = outcome.failure;
  if (!problem.overrides.empty()) out.summary["overrides"] = problem.overrides;
  out.summary.update(outcome.summary);
  out.summary["wall_time_s"] = wall_time_s;
  RequireFinite(out.summary);
  out.files.emplace_back("summary.json", out.summary.dump(2) + "\n");
  for (auto& table : outcome.tables) out.files.push_back(std::move(table));
  out.plot_csv = outcome.plot_csv;
  out.plots = std::move(outcome.plots);
  out.success = outcome.success;
  out.failure = outcome.failure;
  return out;
}

void WriteJobOutput(const JobOutput& out, const std::string& title, bool plots, OutputFolder* folder) {
  folder->Write(out.files);
  if (plots && !out.plot_csv.empty() && !out.plots.empty()) {
    RenderPlots(folder->staging(), out.plot_csv, title, out.plots, folder->cleanup());
  }
  folder->Commit();
}

}  // namespace antenna
