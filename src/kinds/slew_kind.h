#ifndef ANTENNA_KINDS_SLEW_KIND_H_
#define ANTENNA_KINDS_SLEW_KIND_H_

// Job kind "slew": its problem-file reader, its summary and tables, its plots
// (the pure job is jobs/slew_job.h; the contract is kinds/job_kind.h).

#include "kinds/job_kind.h"
#include "jobs/slew_job.h"

namespace antenna {

/// The `slew:` section (angle, torque, profile if `with_profile`, damping,
/// stiffness_scalings, band, horizon, output points) into `input`; the
/// slew_design kind reads the same section without a profile.
void ReadSlewSection(YamlMap& section, SlewJobInput* input, bool with_profile);

/// `shaper` (one name, or one per entry of `modes`), `modes`,
/// `ei_tolerance` of a profile or a slew design section.
void ReadShaperKeys(YamlMap& section, SlewJobInput* input);

/// `input->gains` (report or SI units) to `input->gains_si` on `model`,
/// and the summary's "gains" block. Throws JobInputError.
void ResolveSlewGains(const AntennaModel& model, SlewJobInput* input, nlohmann::json* summary);

/// The slew job's summary, slew.csv and plots (shared with slew_design).
nlohmann::json SlewSummary(const SlewJobInput& input, const SlewJobResult& result);
/// The `slew.profile:` keys of a symmetric_switches profile (its fractions,
/// trims and shaper, as ReadSlewSection reads them): pasted into a `kind:
/// slew` problem with the same slew keys, they evaluate that profile without
/// designing it.
nlohmann::json SlewProfileKeys(const SlewJobInput& input);
/// A stiffness case that did not complete makes the job a failure with that
/// case's termination (if it is not one already).
void SetStiffnessCasesEnding(const SlewJobResult& result, JobOutcome* out);
/// slew.csv, and sensitivity.csv if the profile is shaped.
void AddSlewTables(const SlewJobResult& result, JobOutcome* out);
std::vector<PlotSpec> SlewPlots(const SlewJobResult& result);

struct SlewKind {
  using Input = SlewJobInput;
  static constexpr const char* kName = "slew";
  static constexpr bool kUsesModel = true;
  static Input Read(YamlMap& top);
  static JobOutcome Run(const Problem& problem, const Input& input, const RunControl& control);
};

}  // namespace antenna

#endif  // ANTENNA_KINDS_SLEW_KIND_H_
