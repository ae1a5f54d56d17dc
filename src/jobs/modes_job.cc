#include "jobs/modes_job.h"

namespace antenna {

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
