#include "jobs/slew_design_job.h"

#include <chrono>
#include <stdexcept>

namespace antenna {

bool SlewDesignJobInput::IsValid(std::string* error) const {
  if (slew.profile != SlewProfileKind::kBangBang || !slew.switch_fractions.empty()) {
    if (error) *error = "slew.profile: the design finds the profile";
    return false;
  }
  return slew.IsValid(error) && design.IsValid(error);
}

SlewDesignJobResult RunSlewDesignJob(const AntennaModel& model, const SlewDesignJobInput& in) {
  const auto start = std::chrono::steady_clock::now();
  std::string error;
  if (!in.IsValid(&error)) throw std::invalid_argument(error);
  SlewDesignJobResult r;
  r.design = DesignSymmetricSlew(model, in.slew, in.design);
  r.converged = r.design.best_start >= 0;
  r.verified_start = r.converged ? r.design.best_start : r.design.least_error_start;
  if (r.verified_start >= 0) {
    const SlewDesignStart& best = r.design.starts[r.verified_start];
    SlewJobInput v = in.slew;
    v.profile = SlewProfileKind::kSymmetricSwitches;
    v.switch_fractions = best.fractions;
    v.angle_trim_rad = best.angle_trim_rad;
    v.middle_shift_s = best.middle_shift_s;
    r.best_input = v;
    r.verification = RunSlewJob(model, v);
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace antenna
