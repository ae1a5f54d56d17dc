#include "jobs/design_job.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <random>
#include <stdexcept>
#include <thread>

#include "jobs/modes_job.h"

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
  if (starts < 1 || starts > kMaxStarts) return fail("design.starts: must be between 1 and 256");
  if (threads < 0 || threads > 64) return fail("design.threads: must be between 0 (all cores) and 64");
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

// The largest of max(0, peak |u| - u_max) [Nm] on a grid 10 times finer
// than the samples, max(0, beta_min - beta_k), the frequency windows, and
// instability; never taken from a solver.
double ConstraintViolation(const DesignPlant& plant, const Vector8d& gains, const FormulationOptions& f,
                           const ClosedLoopReport& cl) {
  double violation = 0.0;
  if (f.kind != FormulationKind::kMinPeakTorque) {
    violation = std::max(violation, FinePeakTorque(plant, gains, f) - f.max_torque_Nm);
  }
  if (f.kind != FormulationKind::kMaxDecay) {
    for (size_t k = 0; k < cl.damping_ratios.size(); ++k) {
      violation = std::max(violation, f.min_damping_ratio - cl.damping_ratios[k]);
      const double w = cl.omega_rad_s[k];
      violation = std::max(violation, f.omega_min_rad_s[k] - w);
      if (std::isfinite(f.omega_max_rad_s[k])) violation = std::max(violation, w - f.omega_max_rad_s[k]);
    }
  }
  if (!cl.stable) violation = std::max(violation, -cl.slowest_decay_rate_per_s);
  return std::max(0.0, violation);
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
    // The starts: k = 0 the start gains, k > 0 each gain scaled by a factor
    // in [0.5, 1.5] from a generator seeded by (seed, k).
    r.starts.resize(in.starts);
    for (int k = 0; k < in.starts; ++k) {
      Vector8d g = start_gains;
      if (k > 0) {
        std::mt19937_64 rng(in.seed * 1000003ULL + static_cast<std::uint64_t>(k));
        for (int i = 0; i < 8; ++i) g(i) *= 0.5 + static_cast<double>(rng() >> 11) * 0x1.0p-53;
      }
      r.starts[k].initial_gains = g;
    }
    const auto solve_start = [&](DesignStart* st) {
      const auto t0 = std::chrono::steady_clock::now();
      FormulationOptions f = *formulation;
      // Solve; if the re-check finds the torque above u_max between the
      // samples, lower the sampled limit by the overshoot and solve again
      // from the same start (at most kRefinements times).
      constexpr int kRefinements = 3;
      for (int attempt = 0;; ++attempt) {
        const GainFormulation problem(plant, f);
        const std::vector<double> x0 = problem.StartingPoint(st->initial_gains);
        const OptimizationResult opt = solver.algorithm == "ipopt" ? SolveWithIpopt(problem, x0, solver)
                                                                   : SolveWithNlopt(problem, x0, solver);
        st->solver_termination = opt.termination;
        st->iterations += opt.iterations;
        st->evaluations += opt.evaluations;
        st->gains = problem.Gains(opt.x.data());
        bool moved = false;
        for (size_t i = 0; i < x0.size(); ++i) {
          if (std::abs(opt.x[i] - x0[i]) > 1e-12 * std::max(1.0, std::abs(x0[i]))) moved = true;
        }
        st->termination = opt.ending == SolverEnding::kBudgetExhausted ? DesignTermination::kBudgetExhausted
                          : opt.ending == SolverEnding::kFailed        ? DesignTermination::kSolverFailed
                          : !moved                                     ? DesignTermination::kNoProgress
                                                                       : DesignTermination::kConverged;
        if (in.control && in.control->TimeUp()) st->termination = DesignTermination::kTimeLimit;
        if (st->termination != DesignTermination::kConverged) break;
        if (f.kind == FormulationKind::kMinPeakTorque || attempt == kRefinements) break;
        const double peak = FinePeakTorque(plant, st->gains, f);
        // Inside the limit, or so far outside (an unstable iterate) that no
        // lowered limit helps: the re-check reports it.
        if (!(peak > f.max_torque_Nm) || !(peak < 2.0 * f.max_torque_Nm)) break;
        // The overshoot, plus 1e-4 so that the next peak lands inside.
        f.torque_limit_factor *= (1.0 - 1e-4) * f.max_torque_Nm / peak;
      }
      const ClosedLoopReport cl = AnalyzeClosedLoop(plant, st->gains);
      st->constraint_violation = ConstraintViolation(plant, st->gains, *formulation, cl);
      const Vector8d d = st->gains - formulation->reference_gains;
      st->objective = formulation->kind == FormulationKind::kMaxDecay        ? cl.slowest_decay_rate_per_s
                      : formulation->kind == FormulationKind::kMinPeakTorque ? FinePeakTorque(plant, st->gains, *formulation)
                                                                             : 0.5 * d.dot(formulation->weights.cwiseProduct(d));
      st->wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    // Ipopt (MUMPS) is not safe to run in several threads at once.
    const int hardware = std::max(1u, std::thread::hardware_concurrency());
    const int threads = solver.algorithm == "ipopt" ? 1 : std::min(in.starts, in.threads > 0 ? in.threads : hardware);
    std::atomic<int> next{0};
    std::vector<std::exception_ptr> errors(in.starts);
    const auto worker = [&] {
      for (int k; (k = next.fetch_add(1)) < in.starts;) {
        try {
          solve_start(&r.starts[k]);
        } catch (...) {
          errors[k] = std::current_exception();
        }
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
    // The best converged start that passes the re-check (the lowest index
    // among equals); if none, start 0 as it ended.
    const bool maximize = formulation->kind == FormulationKind::kMaxDecay;
    r.best_start = 0;
    bool found = false;
    for (int k = 0; k < in.starts; ++k) {
      const DesignStart& st = r.starts[k];
      if (st.termination != DesignTermination::kConverged || st.constraint_violation > 1e-6) continue;
      const double best = r.starts[r.best_start].objective;
      if (!found || (maximize ? st.objective > best : st.objective < best)) {
        r.best_start = k;
        found = true;
      }
    }
    const DesignStart& best = r.starts[r.best_start];
    for (const DesignStart& st : r.starts) {
      r.iterations += st.iterations;
      r.evaluations += st.evaluations;
    }
    r.solver = solver.algorithm == "ipopt" ? "ipopt" : "nlopt " + solver.algorithm;
    r.solver_termination = best.solver_termination;
    r.gains_report = best.gains;
    r.has_gains = true;
    r.termination = best.termination;
    r.message = ToString(formulation->kind) + std::string(" by ") + r.solver + ": " + best.solver_termination;
    if (in.starts > 1) {
      r.message += " (start " + std::to_string(r.best_start) + " of " + std::to_string(in.starts) + ")";
    }
  }
  r.design_wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.gains_si = model.normalization_kgm2() * r.gains_report;
  r.closed_loop = AnalyzeClosedLoop(plant, r.gains_report);

  // Re-check the constraints from scratch, never trusting the solver's code.
  if (formulation) {
    r.constraint_violation = ConstraintViolation(plant, r.gains_report, *formulation, r.closed_loop);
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
