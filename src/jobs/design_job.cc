#include "jobs/design_job.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "jobs/maneuver_job.h"

namespace antenna {

ClosedLoopReport AnalyzeClosedLoop(const DesignPlant& plant, const Vector8d& gains) {
  const ModalAnalysis a = AnalyzeModes(plant.A(), plant.ClosedLoopB(gains));
  ClosedLoopReport r;
  r.slowest_decay_rate_per_s = 1e300;
  for (Eigen::Index k = 0; k < a.eigenvalues.size(); ++k) {
    r.eigenvalues.push_back(a.eigenvalues(k));
    r.slowest_decay_rate_per_s = std::min(r.slowest_decay_rate_per_s, -a.eigenvalues(k).real());
  }
  for (const Mode& m : a.modes) {
    r.omega_rad_s.push_back(m.omega_rad_s);
    r.damping_ratios.push_back(m.kind == ModeKind::kOscillatory ? m.damping_ratio
                                                                : (m.kind == ModeKind::kReal ? 1.0 : 0.0));
  }
  r.stable = r.slowest_decay_rate_per_s > 0.0;
  return r;
}

DesignJobResult RunDesignJob(const AntennaModel& model, const DesignJobInput& in) {
  DesignJobResult r;
  r.variant = model.variant();
  r.method = in.method;
  const DesignPlant plant{Linearize(model, in.pitch_angle_rad), model.normalization_kgm2()};
  const auto start = std::chrono::steady_clock::now();
  if (in.method == "eigop") {
    r.solver = "bodden-junkins minimum-norm iteration";
    r.eigop = DesignEigop(plant, in.eigop);
    r.success = r.eigop.termination == EigopTermination::kConverged;
    r.termination = ToString(r.eigop.termination);
    r.message = r.eigop.message;
    r.iterations = r.eigop.iterations;
    r.evaluations = r.eigop.eigen_evaluations;
    r.gains_report = r.eigop.gains;
  } else {
    throw std::invalid_argument("unknown design method '" + in.method + "'");
  }
  r.design_wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.gains_si = model.normalization_kgm2() * r.gains_report;
  r.closed_loop = AnalyzeClosedLoop(plant, r.gains_report);

  // Verification by simulation from the post-maneuver state.
  ResponseJobInput check;
  check.pitch_angle_rad = in.pitch_angle_rad;
  check.initial_deviation = in.verification.initial_deviation;
  if (in.verification.from_own_maneuver) {
    ManeuverJobInput maneuver;
    maneuver.profile.angle_rad = in.pitch_angle_rad;
    maneuver.free_time_s = 0.0;
    maneuver.output_points = 2;
    maneuver.integrator = in.verification.integrator;
    check.initial_deviation = RunManeuverJob(model, maneuver).at_tau2;
    check.initial_deviation[2] -= in.pitch_angle_rad;
  }
  r.initial_deviation = check.initial_deviation;
  check.horizon_s = in.verification.horizon_s;
  check.output_points = in.verification.output_points;
  check.integrator = in.verification.integrator;
  check.gains_si = r.gains_si;
  check.plant = ResponseJobInput::Plant::kLinear;
  r.linear = RunResponseJob(model, check);
  check.plant = ResponseJobInput::Plant::kNonlinear;
  check.saturation_Nm = in.verification.saturation_Nm;
  r.nonlinear = RunResponseJob(model, check);
  r.constraint_violation = std::max(0.0, r.linear.peak_torque_Nm - in.verification.saturation_Nm);
  return r;
}

}  // namespace antenna
