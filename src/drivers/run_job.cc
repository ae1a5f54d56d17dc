#include "drivers/run_job.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "io/json_format.h"
#include "io/yaml_reader.h"
#include "kinds/kind_support.h"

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
  } catch (const TimeLimitReached&) {
    // A long step of the kind stopped at the limit (FE solve, FE slew):
    // its partial results are not a result.
    outcome = JobOutcome{};
    SetTimeLimitEnding(problem, control, &outcome);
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
  // What the result was computed from: the model after defaults and
  // overrides, and the tool that computed it.
  if (problem.uses_model) out.summary["resolved_model"] = SystemParametersJson(problem.variant, problem.system);
  out.summary["tool"] = {{"name", "antenna"}, {"version", ANTENNA_VERSION}, {"build_type", ANTENNA_BUILD_TYPE}};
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

void WriteJobOutput(JobOutput* out, const std::string& title, bool plots, OutputFolder* folder,
                    double time_left_s) {
  // The tables first, then the plots drawn from them, the summary last: a
  // plot step stopped by the time limit turns the result into a failure.
  OutputFiles tables;
  for (const auto& file : out->files) {
    if (file.first != "summary.json") tables.push_back(file);
  }
  folder->Write(tables);
  if (plots && !out->plot_csv.empty() && !out->plots.empty()) {
    try {
      RenderPlots(folder->staging(), out->plot_csv, title, out->plots, folder->cleanup(), time_left_s);
    } catch (const TimeLimitReached&) {
      out->success = false;
      out->failure = "the time limit was reached while drawing the plots (none written)";
      out->summary["success"] = false;
      out->summary["termination"] = "time_limit";
      out->summary["failure"] = out->failure;
      out->plots.clear();
    }
  }
  folder->Write({{"summary.json", out->summary.dump(2) + "\n"}});
  folder->Commit();
}

}  // namespace antenna
