#ifndef ANTENNA_JOBS_MODES_JOB_H_
#define ANTENNA_JOBS_MODES_JOB_H_

// Job "modes": open-loop eigenanalysis at a constant pitch angle (section 4).

#include <string>

#include "linear/eigen_analysis.h"
#include "linear/linearization.h"
#include "model/antenna_model.h"

namespace antenna {

/// Bound on every pitch angle of a problem file [deg].
inline constexpr double kMaxPitchAngleDeg = 360.0;

struct ModesJobInput {
  double pitch_angle_rad = 1.5707963267948966;  ///< (problem file: modes.pitch_angle_deg)
  EigenAnalysisOptions eigen;

  /// Errors name the problem-file key (modes.pitch_angle_deg) first.
  bool IsValid(std::string* error) const;
};

struct ModesJobResult {
  ModelVariant variant = ModelVariant::kConsistent;
  LinearizedSystem system;
  ModalAnalysis analysis;
};

/// Linearizes `model` at `pitch_angle_rad` and solves A z' = B z (4.19).
ModesJobResult RunModesJob(const AntennaModel& model, double pitch_angle_rad,
                           const EigenAnalysisOptions& options = {});

}  // namespace antenna

#endif  // ANTENNA_JOBS_MODES_JOB_H_
