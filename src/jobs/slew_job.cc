#include "jobs/slew_job.h"

namespace antenna {

SlewJobResult RunSlewJob(const AntennaModel& model, const SlewJobInput& input) { return RunSlew(model, input); }

}  // namespace antenna
