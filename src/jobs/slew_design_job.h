#ifndef ANTENNA_JOBS_SLEW_DESIGN_JOB_H_
#define ANTENNA_JOBS_SLEW_DESIGN_JOB_H_

// Job "slew_design": the shortest symmetric multi-switch slew after which
// the dish is quiet (design/slew_design.h), then the best profile simulated
// over the whole horizon as a slew job would (time to quiet, residual
// energy, peak torque, and the stiffness cases of slew.stiffness_scalings).

#include <optional>
#include <string>

#include "design/slew_design.h"
#include "jobs/response_job.h"
#include "jobs/slew_job.h"

namespace antenna {

/// A damping design to choose from (design.damping_candidates: {name,
/// units, values}); gains_si is set by the kind.
struct SlewDampingCandidate {
  std::string name;
  Vector8d gains = Vector8d::Zero();
  GainUnits units = GainUnits::kReport;
  Vector8d gains_si = Vector8d::Zero();
};

/// Its time to quiet on the designed profile: nominal and the worst over
/// the nominal model and slew.stiffness_scalings (absent: not quiet).
struct SlewDampingChoice {
  std::string name;
  std::optional<double> time_to_quiet_s;
  std::optional<double> worst_time_to_quiet_s;
};

inline constexpr int kMaxDampingCandidates = 16;

/// How a slew_design job ends: kCompleted (a start met the constraint and
/// its verification is quiet, exit 0), kInfeasible (no start met it; the
/// least-error start is verified and written, exit 3), kNotQuiet (the
/// verification does not reach quiet within the horizon, exit 3).
enum class SlewDesignJobTermination { kCompleted, kInfeasible, kNotQuiet };
inline constexpr EnumNames<SlewDesignJobTermination, 3> kSlewDesignJobTerminationNames{{{
    {SlewDesignJobTermination::kCompleted, "completed"},
    {SlewDesignJobTermination::kInfeasible, "infeasible"},
    {SlewDesignJobTermination::kNotQuiet, "not_quiet"},
}}};

struct SlewDesignJobInput {
  SlewJobInput slew;            ///< slew: (no profile: the design finds it)
  SlewDesignOptions design;     ///< design:
  /// The damping designs to pick from by the worst time to quiet over the
  /// nominal model and slew.stiffness_scalings (ties: the nominal time,
  /// then the first listed). The profile is designed with the first; the
  /// correction does not depend on the damping (it is off during the
  /// slew). Empty: slew.damping, if any. Not both.
  std::vector<SlewDampingCandidate> damping_candidates;
  bool IsValid(std::string* error) const;
};

struct SlewDesignJobResult {
  SlewDesignResult design;
  /// The best start's profile as a slew job; if no start converged, the
  /// least-error start's (absent if none could be evaluated).
  std::optional<SlewJobInput> best_input;
  std::optional<SlewJobResult> verification;
  int verified_start = -1;
  std::vector<SlewDampingChoice> damping_choices;  ///< one per candidate
  int chosen_damping = -1;                        ///< index into the candidates
  bool converged = false;  ///< the verified start met the design constraint
  /// A damping candidate's run (nominal or a stiffness case) that did not
  /// complete: the choice cannot be made, the job fails with this
  /// termination and message (no other design is chosen instead).
  std::optional<IntegrationTermination> incomplete_candidate;
  std::string incomplete_message;
  double wall_time_s = 0.0;
};

/// Throws std::invalid_argument for input that fails IsValid.
SlewDesignJobResult RunSlewDesignJob(const AntennaModel& model, const SlewDesignJobInput& input);

}  // namespace antenna

#endif  // ANTENNA_JOBS_SLEW_DESIGN_JOB_H_
