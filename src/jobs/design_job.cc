#include "jobs/design_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "jobs/modes_job.h"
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

bool DesignJobInput::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (std::find(DesignMethodNames().begin(), DesignMethodNames().end(), method) == DesignMethodNames().end()) {
    return fail("design.method: unknown method '" + method + "'");
  }
  if (!(std::abs(pitch_angle_rad) <= kMaxPitchAngleDeg * std::numbers::pi / 180.0)) {
    return fail("design.pitch_angle_deg: must be in [-360, 360] deg");
  }
  std::string inner;
  const std::string eigop_section = method == "eigop" ? "design." : "design.eigop_start.";
  if (!eigop.IsValid(&inner)) return fail(eigop_section + inner);
  if (method != "eigop") {
    if (!formulation.IsValid(&inner)) return fail("design." + inner);
    if (!solver.IsValid(&inner)) return fail("design." + inner);
    if (initial_gains && (!initial_gains->allFinite() || initial_gains->cwiseAbs().maxCoeff() > kMaxGainReportUnits)) {
      return fail("design.initial_gains: each must be finite with |g| <= 10 (report units)");
    }
  }
  const DesignVerificationInput& v = verification;
  if (v.from_own_maneuver && !(pitch_angle_rad > 0.0)) {
    return fail("verification.initial_state: own_maneuver slews from 0 to design.pitch_angle_deg, which must be positive");
  }
  for (double x : v.initial_deviation) {
    if (!(std::abs(x) <= kMaxInitialStateMagnitude)) {
      return fail("verification.initial_state: each entry must be in [-10, 10] rad or rad/s");
    }
  }
  if (!(v.horizon_s > 0.0 && v.horizon_s <= kMaxSimulatedTimeS)) return fail("verification.horizon_s: must be in (0, 1e5] s");
  if (v.output_points < 2 || v.output_points > kMaxOutputPoints) {
    return fail("verification.output_points: must be between 2 and 100000");
  }
  if (!(v.saturation_Nm > 0.0 && v.saturation_Nm <= kMaxTorqueNm)) return fail("verification.saturation_Nm: must be in (0, 1e4] Nm");
  if (!v.integrator.IsValid(&inner)) return fail("integrator." + inner);
  return true;
}

namespace {

// The verification's initial state: given, or the model's own bang-bang
// maneuver's state at tau2 (unset if that simulation did not complete).
std::optional<State> PostManeuverState(const AntennaModel& model, const DesignJobInput& in,
                                       std::string* why) {
  if (!in.verification.from_own_maneuver) return in.verification.initial_deviation;
  ManeuverJobInput maneuver;
  maneuver.profile.angle_rad = in.pitch_angle_rad;
  maneuver.free_time_s = 0.0;
  maneuver.output_points = 2;
  maneuver.integrator = in.verification.integrator;
  maneuver.integrator.control = in.control;
  const ManeuverJobResult m = RunManeuverJob(model, maneuver);
  if (!m.at_tau2 || !m.simulation.integration.completed()) {
    *why = "the own maneuver did not complete (" + std::string(ToString(m.simulation.integration.termination)) +
           ": " + m.simulation.integration.message + ")";
    return std::nullopt;
  }
  State z = *m.at_tau2;
  z[2] -= maneuver.profile.angle_rad;
  return z;
}

double FinePeakTorque(const DesignPlant& plant, const Vector8d& gains, const FormulationOptions& f) {
  const TorqueSamples fine = ClosedLoopTorque(plant, gains, f.initial_deviation, f.horizon_s,
                                              10 * (f.samples - 1) + 1, false);
  double peak = 0.0;
  for (double u : fine.torque_Nm) peak = std::max(peak, std::abs(u));
  return peak;
}

}  // namespace

DesignJobResult RunDesignJob(const AntennaModel& model, const DesignJobInput& in) {
  std::string error;
  if (!in.IsValid(&error)) throw std::invalid_argument(error);
  DesignJobResult r;
  r.variant = model.variant();
  r.method = in.method;
  const DesignPlant plant{Linearize(model, in.pitch_angle_rad), model.normalization_kgm2()};
  std::string why;
  const std::optional<State> z0 = PostManeuverState(model, in, &why);
  if (!z0) {
    r.termination = DesignTermination::kStartFailed;
    r.message = why;
    return r;
  }
  r.initial_deviation = *z0;
  const auto start = std::chrono::steady_clock::now();
  std::optional<FormulationOptions> formulation;
  if (in.method != "eigop") {
    formulation = in.formulation;
    formulation->kind = in.method == "min_norm"    ? FormulationKind::kMinNorm
                        : in.method == "max_decay" ? FormulationKind::kMaxDecay
                                                   : FormulationKind::kMinPeakTorque;
    for (int i = 0; i < 8; ++i) formulation->initial_deviation(i) = (*z0)[i];
  }
  if (in.method == "eigop") {
    r.solver = "bodden-junkins minimum-norm iteration";
    r.eigop = DesignEigop(plant, in.eigop);
    r.termination = r.eigop.termination == EigopTermination::kConverged ? DesignTermination::kConverged
                                                                        : DesignTermination::kSolverFailed;
    r.solver_termination = ToString(r.eigop.termination);
    r.message = r.eigop.message;
    r.iterations = r.eigop.iterations;
    r.evaluations = r.eigop.eigen_evaluations;
    r.gains_report = r.eigop.gains;
    r.has_gains = true;
  } else {
    Vector8d start_gains;
    if (in.initial_gains) {
      start_gains = *in.initial_gains;
    } else {
      r.eigop = DesignEigop(plant, in.eigop);
      if (r.eigop.termination != EigopTermination::kConverged) {
        r.termination = DesignTermination::kStartFailed;
        r.solver_termination = ToString(r.eigop.termination);
        r.message = "the EIGOP start of the optimization failed: " + r.eigop.message;
        return r;
      }
      start_gains = r.eigop.gains;
    }
    SolverOptions solver = in.solver;
    solver.control = in.control;
    if (in.control) solver.max_time_s = std::min(solver.max_time_s, std::max(1e-3, in.control->RemainingS()));
    // Solve; if the re-check finds the torque above u_max between the
    // samples, lower the sampled limit by the overshoot and solve again from
    // the same start (at most kRefinements times).
    constexpr int kRefinements = 3;
    for (int attempt = 0;; ++attempt) {
      const GainFormulation problem(plant, *formulation);
      const std::vector<double> x0 = problem.StartingPoint(start_gains);
      const OptimizationResult opt = solver.algorithm == "ipopt" ? SolveWithIpopt(problem, x0, solver)
                                                                 : SolveWithNlopt(problem, x0, solver);
      r.solver = opt.solver;
      r.solver_termination = opt.termination;
      r.iterations += opt.iterations;
      r.evaluations += opt.evaluations;
      r.gains_report = problem.Gains(opt.x.data());
      r.has_gains = true;
      bool moved = false;
      for (size_t i = 0; i < x0.size(); ++i) {
        if (std::abs(opt.x[i] - x0[i]) > 1e-12 * std::max(1.0, std::abs(x0[i]))) moved = true;
      }
      r.termination = opt.ending == SolverEnding::kBudgetExhausted ? DesignTermination::kBudgetExhausted
                      : opt.ending == SolverEnding::kFailed        ? DesignTermination::kSolverFailed
                      : !moved                                     ? DesignTermination::kNoProgress
                                                                   : DesignTermination::kConverged;
      if (in.control && in.control->TimeUp()) r.termination = DesignTermination::kTimeLimit;
      r.message = ToString(formulation->kind) + std::string(" by ") + opt.solver + ": " + opt.termination;
      if (attempt > 0) r.message += " (torque limit refined " + std::to_string(attempt) + " times)";
      if (r.termination != DesignTermination::kConverged) break;
      if (formulation->kind == FormulationKind::kMinPeakTorque || attempt == kRefinements) break;
      const double peak = FinePeakTorque(plant, r.gains_report, *formulation);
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
      violation = std::max(violation, FinePeakTorque(plant, r.gains_report, f) - f.max_torque_Nm);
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
    if (r.termination == DesignTermination::kConverged && r.constraint_violation > 1e-6) {
      r.termination = DesignTermination::kRecheckFailed;
      r.message += "; the re-check finds a constraint violation of " + std::to_string(r.constraint_violation);
    }
  }

  // Verification by simulation from the post-maneuver state.
  ResponseJobInput check;
  check.pitch_angle_rad = in.pitch_angle_rad;
  check.initial_deviation = *z0;
  check.horizon_s = in.verification.horizon_s;
  check.output_points = in.verification.output_points;
  check.integrator = in.verification.integrator;
  check.integrator.control = in.control;
  check.gains_si = r.gains_si;
  check.plant = ResponseJobInput::Plant::kLinear;
  r.linear = RunResponseJob(model, check);
  check.plant = ResponseJobInput::Plant::kNonlinear;
  check.saturation_Nm = in.verification.saturation_Nm;
  r.nonlinear = RunResponseJob(model, check);
  r.verified = true;
  if (!formulation) {
    r.constraint_violation = std::max(0.0, r.linear.peak_torque_Nm - in.verification.saturation_Nm);
  }
  const auto fail_verification = [&](const std::string& what) {
    if (r.termination != DesignTermination::kConverged) return;
    r.termination = DesignTermination::kVerificationFailed;
    r.message += "; verification: " + what;
  };
  for (const ResponseJobResult* v : {&r.linear, &r.nonlinear}) {
    const IntegrationResult& traj = v->simulation.integration;
    if (traj.termination == IntegrationTermination::kTimeLimit) {
      r.termination = DesignTermination::kTimeLimit;
      r.message += "; the verification reached the time limit";
    } else if (!traj.completed()) {
      fail_verification(std::string(v == &r.linear ? "linear" : "nonlinear") + " simulation " +
                        ToString(traj.termination) + ": " + traj.message);
    }
  }
  if (formulation && formulation->kind != FormulationKind::kMinPeakTorque &&
      r.linear.peak_torque_Nm > formulation->max_torque_Nm * (1.0 + 1e-6)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the linear closed loop needs %.4g Nm over %.4g s, above max_torque_Nm = %.4g",
                  r.linear.peak_torque_Nm, in.verification.horizon_s, formulation->max_torque_Nm);
    fail_verification(buf);
  }
  r.success = r.termination == DesignTermination::kConverged;
  return r;
}

}  // namespace antenna
