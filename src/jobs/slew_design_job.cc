#include "jobs/slew_design_job.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>

namespace antenna {

bool SlewDesignJobInput::IsValid(std::string* error) const {
  if (slew.profile != SlewProfileKind::kBangBang || !slew.switch_fractions.empty()) {
    if (error) *error = "slew.profile: the design finds the profile";
    return false;
  }
  if (damping_candidates.size() > static_cast<size_t>(kMaxDampingCandidates)) {
    if (error) *error = "design.damping_candidates: at most " + std::to_string(kMaxDampingCandidates);
    return false;
  }
  if (!damping_candidates.empty() && slew.gains) {
    if (error) *error = "design.damping_candidates: give either slew.damping or the candidates";
    return false;
  }
  for (size_t i = 0; i < damping_candidates.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (damping_candidates[i].name == damping_candidates[j].name) {
        if (error) *error = "design.damping_candidates: the name '" + damping_candidates[i].name + "' twice";
        return false;
      }
  return slew.IsValid(error) && design.IsValid(error);
}

SlewDesignJobResult RunSlewDesignJob(const AntennaModel& model, const SlewDesignJobInput& in) {
  const auto start = std::chrono::steady_clock::now();
  std::string error;
  if (!in.IsValid(&error)) throw std::invalid_argument(error);
  SlewDesignJobResult r;
  SlewJobInput designed_with = in.slew;
  if (!in.damping_candidates.empty()) designed_with.gains_si = in.damping_candidates.front().gains_si;
  r.design = DesignSymmetricSlew(model, designed_with, in.design);
  r.converged = r.design.best_start >= 0;
  r.verified_start = r.converged ? r.design.best_start : r.design.least_error_start;
  if (r.verified_start >= 0) {
    const SlewDesignStart& best = r.design.starts[r.verified_start];
    SlewJobInput v = in.slew;
    v.profile = SlewProfileKind::kSymmetricSwitches;
    v.switch_fractions = best.fractions;
    v.angle_trim_rad = best.angle_trim_rad;
    v.middle_shift_s = best.middle_shift_s;
    if (in.damping_candidates.empty()) {
      r.best_input = v;
      r.verification = RunSlewJob(model, v);
    } else {
      // Each candidate on the designed profile; the best worst case wins.
      auto key = [](const SlewDampingChoice& c) {
        const double inf = std::numeric_limits<double>::infinity();
        return std::pair{c.worst_time_to_quiet_s.value_or(inf), c.time_to_quiet_s.value_or(inf)};
      };
      for (size_t i = 0; i < in.damping_candidates.size(); ++i) {
        SlewJobInput c = v;
        c.gains_si = in.damping_candidates[i].gains_si;
        SlewJobResult run = RunSlewJob(model, c);
        const SlewStiffnessCase* broken = run.FirstIncompleteCase();
        if (!run.simulation.integration.completed() || broken) {
          r.incomplete_candidate =
              broken ? broken->termination : run.simulation.integration.termination;
          char what[160];
          std::snprintf(what, sizeof what, "damping candidate %s: %s", in.damping_candidates[i].name.c_str(),
                        broken ? ("the stiffness case x" + std::to_string(broken->scaling)).c_str()
                               : "the nominal simulation");
          r.incomplete_message = std::string(what) + " ended with " + ToString(*r.incomplete_candidate) + ": " +
                                 (broken ? broken->message : run.simulation.integration.message);
          r.best_input = c;
          r.verification = std::move(run);
          r.chosen_damping = -1;
          break;
        }
        SlewDampingChoice choice{in.damping_candidates[i].name, run.time_to_quiet_s, run.time_to_quiet_s};
        for (const SlewStiffnessCase& sc : run.stiffness_cases) {
          if (!sc.time_to_quiet_s || !choice.worst_time_to_quiet_s) {
            choice.worst_time_to_quiet_s.reset();
            break;
          }
          choice.worst_time_to_quiet_s = std::max(*choice.worst_time_to_quiet_s, *sc.time_to_quiet_s);
        }
        r.damping_choices.push_back(choice);
        if (r.chosen_damping < 0 || key(choice) < key(r.damping_choices[r.chosen_damping])) {
          r.chosen_damping = static_cast<int>(i);
          r.best_input = c;
          r.verification = std::move(run);
        }
      }
    }
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace antenna
