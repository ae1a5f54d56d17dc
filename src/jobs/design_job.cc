#include "jobs/design_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "design/closed_loop_response.h"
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

namespace {

State PostManeuverState(const AntennaModel& model, const DesignJobInput& in) {
  if (!in.verification.from_own_maneuver) return in.verification.initial_deviation;
  ManeuverJobInput maneuver;
  maneuver.profile.angle_rad = in.pitch_angle_rad;
  maneuver.free_time_s = 0.0;
  maneuver.output_points = 2;
  maneuver.integrator = in.verification.integrator;
  State z = RunManeuverJob(model, maneuver).at_tau2;
  z[2] -= in.pitch_angle_rad;
  return z;
}

}  // namespace

DesignJobResult RunDesignJob(const AntennaModel& model, const DesignJobInput& in) {
  DesignJobResult r;
  r.variant = model.variant();
  r.method = in.method;
  const DesignPlant plant{Linearize(model, in.pitch_angle_rad), model.normalization_kgm2()};
  const State z0 = PostManeuverState(model, in);
  const auto start = std::chrono::steady_clock::now();
  std::optional<FormulationOptions> formulation;
  if (in.method != "eigop") {
    formulation = in.formulation;
    formulation->kind = in.method == "min_norm"    ? FormulationKind::kMinNorm
                        : in.method == "max_decay" ? FormulationKind::kMaxDecay
                        : in.method == "min_peak_torque"
                            ? FormulationKind::kMinPeakTorque
                            : throw std::invalid_argument("unknown design method '" + in.method + "'");
    for (int i = 0; i < 8; ++i) formulation->initial_deviation(i) = z0[i];
  }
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
    Vector8d start_gains;
    if (in.initial_gains) {
      start_gains = *in.initial_gains;
    } else {
      r.eigop = DesignEigop(plant, in.eigop);
      if (r.eigop.termination != EigopTermination::kConverged) {
        throw std::runtime_error("the EIGOP start of the optimization failed: " + r.eigop.message);
      }
      start_gains = r.eigop.gains;
    }
    // Solve; if the re-check finds the torque above u_max between the
    // samples, lower the sampled limit by the overshoot and solve again from
    // the same start (at most kRefinements times).
    constexpr int kRefinements = 3;
    for (int attempt = 0;; ++attempt) {
      const GainFormulation problem(plant, *formulation);
      const std::vector<double> x0 = problem.StartingPoint(start_gains);
      const OptimizationResult opt = in.solver.algorithm == "ipopt"
                                         ? SolveWithIpopt(problem, x0, in.solver)
                                         : SolveWithNlopt(problem, x0, in.solver);
      r.solver = opt.solver;
      r.solver_termination = opt.termination;
      r.iterations += opt.iterations;
      r.evaluations += opt.evaluations;
      r.gains_report = problem.Gains(opt.x.data());
      r.success = opt.solver_success;
      r.termination = opt.termination;
      r.message = ToString(formulation->kind) + std::string(" by ") + opt.solver + ": " +
                  opt.termination;
      if (attempt > 0) r.message += " (torque limit refined " + std::to_string(attempt) + " times)";
      if (formulation->kind == FormulationKind::kMinPeakTorque || attempt == kRefinements) break;
      const TorqueSamples fine =
          ClosedLoopTorque(plant, r.gains_report, formulation->initial_deviation,
                           formulation->horizon_s, 10 * (formulation->samples - 1) + 1, false);
      double peak = 0.0;
      for (double u : fine.torque_Nm) peak = std::max(peak, std::abs(u));
      if (peak <= formulation->max_torque_Nm) break;
      // The overshoot, plus 1e-4 so that the next peak lands inside.
      formulation->torque_limit_factor *= (1.0 - 1e-4) * formulation->max_torque_Nm / peak;
    }
  }
  r.design_wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.gains_si = model.normalization_kgm2() * r.gains_report;
  r.closed_loop = AnalyzeClosedLoop(plant, r.gains_report);

  // Re-check the constraints from scratch, never trusting the solver's code.
  if (formulation) {
    const FormulationOptions& f = *formulation;
    double violation = 0.0;
    if (f.kind != FormulationKind::kMinPeakTorque) {
      const TorqueSamples fine = ClosedLoopTorque(plant, r.gains_report, f.initial_deviation,
                                                  f.horizon_s, 10 * (f.samples - 1) + 1, false);
      double peak = 0.0;
      for (double u : fine.torque_Nm) peak = std::max(peak, std::abs(u));
      violation = std::max(violation, peak - f.max_torque_Nm);
    }
    if (f.kind != FormulationKind::kMaxDecay) {
      for (size_t k = 0; k < r.closed_loop.damping_ratios.size(); ++k) {
        violation = std::max(violation, f.min_damping_ratio - r.closed_loop.damping_ratios[k]);
        const double w = r.closed_loop.omega_rad_s[k];
        violation = std::max(violation, f.omega_min_rad_s[k] - w);
        if (std::isfinite(f.omega_max_rad_s[k])) violation = std::max(violation, w - f.omega_max_rad_s[k]);
      }
    }
    if (!r.closed_loop.stable) violation = std::max(violation, -r.closed_loop.slowest_decay_rate_per_s);
    r.constraint_violation = std::max(0.0, violation);
    // Feasible to 1e-6 (Nm, or in the damping ratio) counts as met.
    if (r.success && r.constraint_violation > 1e-6) {
      r.success = false;
      r.termination = "recheck_failed";
      r.message += "; the re-check finds a constraint violation of " +
                   std::to_string(r.constraint_violation);
    }
  }

  // Verification by simulation from the post-maneuver state.
  ResponseJobInput check;
  check.pitch_angle_rad = in.pitch_angle_rad;
  check.initial_deviation = z0;
  r.initial_deviation = z0;
  check.horizon_s = in.verification.horizon_s;
  check.output_points = in.verification.output_points;
  check.integrator = in.verification.integrator;
  check.gains_si = r.gains_si;
  check.plant = ResponseJobInput::Plant::kLinear;
  r.linear = RunResponseJob(model, check);
  check.plant = ResponseJobInput::Plant::kNonlinear;
  check.saturation_Nm = in.verification.saturation_Nm;
  r.nonlinear = RunResponseJob(model, check);
  if (!formulation) {
    r.constraint_violation = std::max(0.0, r.linear.peak_torque_Nm - in.verification.saturation_Nm);
  }
  return r;
}

}  // namespace antenna
