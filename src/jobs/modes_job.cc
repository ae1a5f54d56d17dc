#include "jobs/modes_job.h"

#include <cmath>
#include <numbers>

namespace antenna {

bool ModesJobInput::IsValid(std::string* error) const {
  if (std::abs(pitch_angle_rad) <= kMaxPitchAngleDeg * std::numbers::pi / 180.0) return true;
  if (error) *error = "modes.pitch_angle_deg: must be in [-360, 360] deg";
  return false;
}

ModesJobResult RunModesJob(const AntennaModel& model, double pitch_angle_rad,
                           const EigenAnalysisOptions& options) {
  ModesJobResult result;
  result.variant = model.variant();
  result.system = Linearize(model, pitch_angle_rad);
  result.analysis = AnalyzeModes(result.system.FirstOrderA(),
                                 result.system.FirstOrderB(), options);
  return result;
}

}  // namespace antenna
