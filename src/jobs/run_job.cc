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
    } else if (problem.kind == JobKind::kModes) {
      const AntennaModel model(problem.system, problem.variant);
      const ModesJobResult r = RunModesJob(model, problem.pitch_angle_rad, problem.eigen);
      out.summary = ToJson(r);
      out.files.emplace_back("eigenvalues.csv", EigenvaluesCsv(r));
    } else if (problem.kind == JobKind::kManeuver) {
      const AntennaModel model(problem.system, problem.variant);
      const ManeuverJobResult r = RunManeuverJob(model, problem.maneuver);
      out.summary = ToJson(r, problem.maneuver.integrator);
      out.files.emplace_back("maneuver.csv", ManeuverCsv(r));
      out.plot_csv = "maneuver.csv";
    } else if (problem.kind == JobKind::kDesign) {
      const AntennaModel model(problem.system, problem.variant);
      const DesignJobResult r = RunDesignJob(model, problem.design);
      out.summary = ToJson(r);
      out.files.emplace_back("closed_loop.csv", DesignCsv(r));
      out.plot_csv = "closed_loop.csv";
    } else {
      const AntennaModel model(problem.system, problem.variant);
      ResponseJobInput input = problem.response;
      if (!problem.gain_units.empty()) {
        input.gains_si = problem.gain_units == "report"
                             ? GainsToSi(problem.gains_as_given, model.normalization_kgm2())
                             : problem.gains_as_given;
        const Vector8d report = *input.gains_si / model.normalization_kgm2();
        out.summary["gains"]["report_units"] = std::vector<double>(report.data(), report.data() + 8);
        out.summary["gains"]["si"] =
            std::vector<double>(input.gains_si->data(), input.gains_si->data() + 8);
      }
      const ResponseJobResult r = RunResponseJob(model, input);
      const nlohmann::json gains = out.summary["gains"];
      out.summary = ToJson(r, input.integrator);
      if (!gains.is_null()) out.summary["gains"] = gains;
      out.files.emplace_back("response.csv", ResponseCsv(r));
      out.plot_csv = "response.csv";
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
