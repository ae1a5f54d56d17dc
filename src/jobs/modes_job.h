#ifndef ANTENNA_JOBS_MODES_JOB_H_
#define ANTENNA_JOBS_MODES_JOB_H_

// Job "modes": open-loop eigenanalysis at a constant pitch angle (section 4).

#include "linear/eigen_analysis.h"
#include "linear/linearization.h"
#include "model/antenna_model.h"

namespace antenna {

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
