#include "jobs/design_job.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "core/parallel_for.h"
#include "jobs/modes_job.h"

#include "design/closed_loop_response.h"
#include "design/controller_registry.h"
#include "design/formulation_registry.h"
#include "design/multi_start.h"
#include "jobs/maneuver_job.h"

namespace antenna {

const std::vector<std::string>& DesignMethodNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"eigop"};
    for (const std::string& objective : ObjectiveNames()) n.push_back(objective);
    return n;
  }();
  return names;
}

const OptionSchema<DesignVerificationInput>& DesignVerificationSchema() {
  using O = DesignVerificationInput;
  static const OptionSchema<O> schema = {
      NumberOption("horizon_s", &O::horizon_s, Closed(kMinSimulatedTimeS, kMaxSimulatedTimeS), "s",
                   "the nonlinear maneuver check simulates [0, T] after the slew"),
      IntegerOption("output_points", &O::output_points, 2, kMaxOutputPoints, "samples of closed_loop.csv"),
      NumberOption("saturation_Nm", &O::saturation_Nm, OpenClosed(0.0, kMaxTorqueNm), "Nm",
                   "the nonlinear check clips the motor here"),
  };
  return schema;
}

const OptionSchema<DesignJobInput>& DesignStartsSchema() {
  using O = DesignJobInput;
  static const OptionSchema<O> schema = {
      IntegerOption("starts", &O::starts, 1, O::kMaxStarts, "multi-start: the number of starts"),
      IntegerOption("threads", &O::threads, 0, 64, "threads for the starts (Ipopt: one at a time)", "all cores"),
  };
  return schema;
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
    // A robust design's set, refinement and dense check take the 8 gains
    // of a controller without states.
    if (formulation.controller.measurement_filter_rad_s != 0.0 && robust) {
      return fail("design.measurement_filter_rad_s: a robust design (models, uncertainty, robust) takes a controller "
                  "without states (leave the roll-off out)");
    }
    if (!solver.IsValid(&inner)) return fail("design." + inner);
    if (initial_gains && (!initial_gains->allFinite() || initial_gains->cwiseAbs().maxCoeff() > kMaxGainReportUnits)) {
      return fail("design.initial_gains: each must be finite with |g| <= 10 (report units)");
    }
    // A given start the structure cannot realise would be changed silently.
    if (initial_gains) {
      const GainStructure structure = MakeControllerStructure(formulation.controller, 1.0);
      const Vector8d off = *initial_gains - structure.Project(*initial_gains);
      for (int i = 0; i < 8; ++i) {
        if (off(i) != 0.0) {
          return fail("design.initial_gains: g" + std::to_string(i + 1) + " must be 0: " + DesignStateNames()[i] +
                      " is not measured by controller " + formulation.controller.structure);
        }
      }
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
  if (!CheckOptions(DesignVerificationSchema(), v, &inner)) return fail("verification." + inner);
  if (!v.integrator.IsValid(&inner)) return fail("integrator." + inner);
  if (!CheckOptions(DesignStartsSchema(), *this, &inner)) return fail("design." + inner);
  if (robust) {
    if (method == "eigop") return fail("design.method: a robust design (models, uncertainty, robust) needs an optimization method, not eigop");
    if (!robust->IsValid(&inner)) return fail(inner);
    if (robust->member_state == MemberStateSource::kOwnManeuver && !v.from_own_maneuver) {
      return fail("robust.member_state: own_maneuver needs verification.initial_state: own_maneuver (or member_state: nominal)");
    }
  }
  return true;
}

std::optional<State> DesignPostManeuverState(const AntennaModel& model, const DesignJobInput& in,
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

namespace {

// The margins and L(j w) of a stable design (a controller with states: of
// its realisation, r->controller, closed around the plant as systems).
void AddLoopMargins(const DesignPlant& plant, DesignJobResult* r) {
  if (!r->closed_loop.stable) return;
  if (r->controller.num_states() > 0) {
    const StateSpaceSystem system = DesignPlantSystem(plant);
    r->margins = ComputeLoopMargins(system, r->controller);
    r->loop_response = LoopFrequencyResponse(system, r->controller);
    return;
  }
  r->margins = ComputeLoopMargins(plant, r->gains_report);
  r->loop_response = LoopFrequencyResponse(plant, r->gains_report);
}

}  // namespace

namespace {

// A design whose loop is not stable is no design, whatever the solver said
// (a structure that cannot move an eigenvalue off the axis converges there).
void RequireStableLoop(DesignJobResult* r) {
  if (r->termination != DesignTermination::kConverged || r->closed_loop.stable) return;
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "; the designed loop is not stable: its slowest decay rate is %.3g 1/s, not above the stability floor "
                "of %.3g 1/s",
                r->closed_loop.slowest_decay_rate_per_s, kStabilityFloorPerS);
  r->termination = DesignTermination::kUnstableLoop;
  r->message += buf;
}

}  // namespace

DesignTermination NoStartTermination(const std::vector<DesignStart>& starts) {
  if (starts.empty()) return DesignTermination::kStartFailed;
  const DesignTermination first = starts.front().termination;
  return first == DesignTermination::kStartFailed || first == DesignTermination::kTimeLimit
             ? first
             : DesignTermination::kSolverFailed;
}

void VerifyDesign(const AntennaModel& model, const DesignJobInput& in, const FormulationOptions* formulation,
                  DesignJobResult* r) {
  // Verification by simulation from the post-maneuver state.
  ResponseJobInput check;
  check.pitch_angle_rad = in.pitch_angle_rad;
  check.initial_deviation = r->initial_deviation;
  check.horizon_s = in.verification.horizon_s;
  check.output_points = in.verification.output_points;
  check.integrator = in.verification.integrator;
  check.integrator.control = in.control;
  if (r->controller.num_states() > 0) {
    check.controller = MotorControllerOf(r->controller);  // its states from 0 (MemberLoop)
  } else {
    check.gains_si = r->gains_si;
  }
  check.plant = ResponseJobInput::Plant::kLinear;
  r->linear = RunResponseJob(model, check);
  check.plant = ResponseJobInput::Plant::kNonlinear;
  check.saturation_Nm = in.verification.saturation_Nm;
  r->nonlinear = RunResponseJob(model, check);
  r->verified = true;
  if (!formulation) {  // EIGOP's violation: its linear verification's (unknown if that did not finish)
    r->constraint_violation = r->linear.simulation.integration.completed()
                                  ? std::max(0.0, r->linear.peak_torque_Nm - in.verification.saturation_Nm)
                                  : std::numeric_limits<double>::quiet_NaN();
  }
  const auto fail_verification = [&](const std::string& what) {
    if (r->termination != DesignTermination::kConverged) return;
    r->termination = DesignTermination::kVerificationFailed;
    r->message += "; verification: " + what;
  };
  for (const ResponseJobResult* v : {&r->linear, &r->nonlinear}) {
    const IntegrationResult& traj = v->simulation.integration;
    if (traj.termination == IntegrationTermination::kTimeLimit) {
      if (r->termination != DesignTermination::kTimeLimit) r->message += "; the verification reached the time limit";
      r->termination = DesignTermination::kTimeLimit;
    } else if (!traj.completed()) {
      fail_verification(std::string(v == &r->linear ? "linear" : "nonlinear") + " simulation " +
                        ToString(traj.termination) + ": " + traj.message);
    }
  }
  if (formulation && HoldsAsConstraint(ObjectiveNamed(formulation->objective), "torque") &&
      r->linear.peak_torque_Nm > formulation->max_torque_Nm * (1.0 + 1e-6)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the linear closed loop needs %.4g Nm over %.4g s, above max_torque_Nm = %.4g",
                  r->linear.peak_torque_Nm, in.verification.horizon_s, formulation->max_torque_Nm);
    fail_verification(buf);
  }
}

DesignStartsResult SolveDesignStarts(const std::vector<FormulationMember>& members, const FormulationOptions& formulation,
                                     const SolverOptions& solver, const std::vector<StartPoint>& points, int threads_wanted,
                                     const RunControl* control) {
  if (members.empty()) throw std::invalid_argument("members: at least one model is needed");
  DesignStartsResult result;
  const int count = static_cast<int>(points.size());
  result.starts.resize(count);
  // Each start on the controller structure (for the state feedback the
  // start itself; for measured states the gains on the others set to 0).
  const GainStructure structure =
      MakeControllerStructure(formulation.controller, members.front().plant.normalization_kgm2);
  for (int k = 0; k < count; ++k) {
    result.starts[k].initial_gains = structure.Project(points[k].gains);
    result.starts[k].origin = points[k].origin;
  }
  // The members with the formulation's own initial state (one member: the
  // nominal design; its peak refinement and re-check use that state).
  const auto fine_peak = [&](const Vector8d& g, const FormulationOptions& f) {
    double peak = 0.0;
    for (const FormulationMember& m : members) {
      FormulationOptions o = f;
      o.initial_deviation = m.initial_deviation;
      const double p = DesignFinePeakTorque(m, g, o);
      if (!(p <= peak)) peak = p;
    }
    return peak;
  };
  const auto solve_start = [&](DesignStart* st) {
    const auto t0 = std::chrono::steady_clock::now();
    FormulationOptions f = formulation;
    st->gains = st->initial_gains;
    // A start that ends without an evaluable design: no objective, an
    // unbounded violation, so it is never the best start.
    const auto give_up = [&](DesignTermination termination, const std::string& why) {
      st->termination = termination;
      st->message = why;
      st->objective = std::numeric_limits<double>::quiet_NaN();
      st->constraint_violation = std::numeric_limits<double>::infinity();
      st->wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    // A start that begins after the time limit does no work at all (no
    // formulation, no re-check): it ends time_limit with nothing to report.
    if (control && control->TimeUp()) {
      st->objective_at_start = std::numeric_limits<double>::quiet_NaN();
      st->started = false;
      return give_up(DesignTermination::kTimeLimit, "not started: the time limit was reached before this start");
    }
    const std::string cannot_evaluate = "the start's closed loop cannot be evaluated: ";
    try {
      st->objective_at_start = RecheckMembers(members, st->initial_gains, f).objective;
    } catch (const std::exception& e) {
      st->objective_at_start = std::numeric_limits<double>::quiet_NaN();
      return give_up(DesignTermination::kStartFailed, cannot_evaluate + e.what());
    }
    if (!std::isfinite(st->objective_at_start)) {
      return give_up(DesignTermination::kStartFailed,
                     "the start's closed-loop torque overflows over the horizon (an unstable start)");
    }
    // Solve; if the re-check finds the torque above u_max between the
    // constraint grid points, lower the limit by the overshoot and solve
    // again from the same start (at most kRefinements times).
    constexpr int kRefinements = 3;
    for (int attempt = 0;; ++attempt) {
      std::optional<GainFormulation> problem;
      try {
        problem.emplace(members, f, st->initial_gains);
      } catch (const std::invalid_argument&) {
        throw;  // options that passed IsValid: a bug, not a failed start
      } catch (const std::exception& e) {
        return give_up(DesignTermination::kStartFailed, cannot_evaluate + e.what());
      }
      const OptimizationResult opt = SolveGainProblem(*problem, solver);
      const std::vector<double>& x0 = problem->StartingPoint();
      st->solver_termination = opt.termination;
      st->iterations += opt.iterations;
      st->evaluations += opt.evaluations;
      st->restarts += opt.restarts;
      st->polish_steps += opt.polish_steps;
      st->polish_accepted += opt.polish_accepted;
      st->gains = problem->Gains(opt.x.data());
      if (!st->gains.allFinite()) {
        st->gains = st->initial_gains;
        return give_up(DesignTermination::kSolverFailed, "the solver returned a non-finite point");
      }
      bool moved = false;
      for (size_t i = 0; i < x0.size(); ++i) {
        if (std::abs(opt.x[i] - x0[i]) > 1e-12 * std::max(1.0, std::abs(x0[i]))) moved = true;
      }
      // Converged: the engine's first-order check holds where the solver
      // ended (whatever its flag: a start at an optimum, a rounding limit
      // at one), or the solver converged after it moved.
      st->kkt = opt.kkt;
      st->slack_lag = opt.slack_lag;
      st->termination = opt.kkt.satisfied                             ? DesignTermination::kConverged
                        : opt.ending == SolverEnding::kBudgetExhausted ? DesignTermination::kBudgetExhausted
                        : opt.ending == SolverEnding::kFailed        ? DesignTermination::kSolverFailed
                        : !moved                                     ? DesignTermination::kNoProgress
                                                                     : DesignTermination::kConverged;
      if (control && control->TimeUp()) st->termination = DesignTermination::kTimeLimit;
      if (st->termination != DesignTermination::kConverged) break;
      if (!HoldsAsConstraint(ObjectiveNamed(f.objective), "torque") || attempt == kRefinements) break;
      const double peak = fine_peak(st->gains, f);
      // Inside the limit, or so far outside (an unstable iterate) that no
      // lowered limit helps: the re-check reports it.
      if (!(peak > f.max_torque_Nm) || !(peak < 2.0 * f.max_torque_Nm)) break;
      // The overshoot, plus 1e-4 so that the next peak lands inside.
      f.torque_limit_factor *= (1.0 - 1e-4) * f.max_torque_Nm / peak;
    }
    try {
      const MembersRecheck check = RecheckMembers(members, st->gains, formulation);
      st->constraint_violation = check.constraint_violation;
      st->objective = check.objective;
      // A start is converged only if its design also passes the re-check
      // (feasible to 1e-6, Nm or in the damping ratio).
      if (st->termination == DesignTermination::kConverged && st->constraint_violation > 1e-6) {
        st->termination = DesignTermination::kRecheckFailed;
        st->message = "the re-check finds a constraint violation of " + std::to_string(st->constraint_violation);
      }
    } catch (const std::exception& e) {
      // The solver ended where the closed loop has no eigendecomposition.
      return give_up(st->termination == DesignTermination::kConverged ? DesignTermination::kSolverFailed
                                                                      : st->termination,
                     std::string("the final closed loop cannot be evaluated: ") + e.what());
    }
    st->wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  // A solver that is not thread safe (Ipopt: MUMPS) runs its starts one
  // after the other. Every start runs (each honours the time limit itself
  // and ends time_limit), so no start is left without a termination.
  RunControl::Progress progress(control, "design starts", count, "starts");
  ParallelForOptions parallel;
  parallel.threads = SolverTraitsOf(solver.algorithm).thread_safe ? threads_wanted : 1;
  parallel.progress = &progress;
  ParallelFor(count, parallel, [&](std::int64_t k) { solve_start(&result.starts[static_cast<size_t>(k)]); });
  // The best converged start that passes the re-check (the lowest index
  // among equals). If none converged, the best point any start reached is
  // kept with its termination: the best objective among the feasible ones
  // (re-check violation <= 1e-6), else the least violation. If no start
  // could be evaluated, best_start = -1.
  const bool maximize = ObjectiveNamed(formulation.objective).sense() == ObjectiveSense::kMaximize;
  const auto better = [&](const DesignStart& a, const DesignStart& b) {  // a strictly better than b
    const bool fa = a.constraint_violation <= 1e-6, fb = b.constraint_violation <= 1e-6;
    if (fa != fb) return fa;
    if (!fa) return a.constraint_violation < b.constraint_violation;
    return maximize ? a.objective > b.objective : a.objective < b.objective;
  };
  for (int k = 0; k < count; ++k) {
    const DesignStart& st = result.starts[k];
    if (!std::isfinite(st.objective) || !std::isfinite(st.constraint_violation)) continue;
    if (result.best_start < 0 || better(st, result.starts[result.best_start])) result.best_start = k;
  }
  if (result.best_start < 0) return result;
  for (int k = 0; k < count; ++k) {
    const DesignStart& st = result.starts[k];
    if (st.termination != DesignTermination::kConverged || st.constraint_violation > 1e-6) continue;
    const double best = result.starts[result.best_start].objective;
    if (!result.found || (maximize ? st.objective > best : st.objective < best)) {
      result.best_start = k;
      result.found = true;
    }
  }
  return result;
}

namespace {
// The design's controller as its structure realises it (the summary's
// `controller`); the gains are the structure's by construction.
void SetController(const ControllerOptions& options, double normalization_kgm2, DesignJobResult* r) {
  const GainStructure structure = MakeControllerStructure(options, normalization_kgm2);
  if ((structure.Project(r->gains_report) - r->gains_report).cwiseAbs().maxCoeff() >
      1e-12 * std::max(1.0, r->gains_report.cwiseAbs().maxCoeff())) {
    throw std::logic_error("design: the gains are not of the controller structure " + std::string(structure.name()));
  }
  r->controller_structure = structure.name();
  r->controller = structure.Realize(structure.Parameters(r->gains_report));
}
}  // namespace

SolverOptions SolverOptionsFor(const DesignJobInput& in) {
  SolverOptions solver = in.solver;
  solver.control = in.control;
  if (in.control) solver.max_time_s = std::min(solver.max_time_s, std::max(1e-3, in.control->RemainingS()));
  return solver;
}

DesignJobResult RunDesignJob(const AntennaModel& model, const DesignJobInput& in) {
  std::string error;
  if (!in.IsValid(&error)) throw std::invalid_argument(error);
  if (in.robust) {
    DesignJobResult r = RunRobustDesignJob(model, in);
    if (!r.has_gains) return r;
    const DesignPlant plant{Linearize(model, in.pitch_angle_rad), model.normalization_kgm2()};
    r.gains_si = model.normalization_kgm2() * r.gains_report;
    SetController(in.formulation.controller, model.normalization_kgm2(), &r);
    r.closed_loop = AnalyzeDesignClosedLoop(plant, r.gains_report, in.formulation.controller);
    AddLoopMargins(plant, &r);
    RequireStableLoop(&r);
    FormulationOptions f = in.formulation;
    f.objective = ObjectiveNamed(in.method).name();
    VerifyDesign(model, in, &f, &r);
    r.success = r.termination == DesignTermination::kConverged;
    return r;
  }
  DesignJobResult r;
  r.variant = model.variant();
  r.method = in.method;
  const DesignPlant plant{Linearize(model, in.pitch_angle_rad), model.normalization_kgm2()};
  std::string why;
  const std::optional<State> z0 = DesignPostManeuverState(model, in, &why);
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
    formulation->objective = ObjectiveNamed(in.method).name();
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
    const SolverOptions solver = SolverOptionsFor(in);
    // The starts (design/multi_start.h): the start gains, the EIGOP family,
    // seeded random perturbations.
    const std::vector<StartPoint> points = MultiStartPoints(plant, start_gains, in.eigop, in.starts, in.seed);
    const std::vector<FormulationMember> members{{plant, formulation->initial_deviation, 1.0}};
    DesignStartsResult solved = SolveDesignStarts(members, *formulation, solver, points, in.threads, in.control);
    r.starts = std::move(solved.starts);
    r.best_start = solved.best_start;
    for (const DesignStart& st : r.starts) {
      r.iterations += st.iterations;
      r.evaluations += st.evaluations;
    }
    r.solver = SolverDisplayName(solver.algorithm);
    if (r.best_start < 0) {
      r.best_start = 0;
      r.termination = NoStartTermination(r.starts);
      r.solver_termination = r.starts[0].solver_termination;
      r.message = "no start could be evaluated: " + r.starts[0].message;
      r.design_wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return r;
    }
    const DesignStart& best = r.starts[r.best_start];
    r.objective = best.objective;
    r.objective_at_start = best.objective_at_start;
    r.constraint_violation = best.constraint_violation;  // ConstraintViolation of these gains
    r.solver_termination = best.solver_termination;
    r.gains_report = best.gains;
    r.has_gains = true;
    r.termination = best.termination;
    r.message = formulation->objective + std::string(" by ") + r.solver + ": " + best.solver_termination;
    if (!best.message.empty()) r.message += "; " + best.message;
    if (!solved.found) {
      r.message += best.constraint_violation <= 1e-6
                       ? "; no start converged: the best feasible point any start reached is reported (polish it "
                         "with design.initial_gains and design.starts: 1)"
                       : "; no start converged and none is feasible: the least violation is reported";
    }
    if (in.starts > 1) {
      r.message += " (start " + std::to_string(r.best_start) + " of " + std::to_string(in.starts) + ")";
    }
  }
  r.design_wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.gains_si = model.normalization_kgm2() * r.gains_report;
  const ControllerOptions controller = formulation ? formulation->controller : ControllerOptions{};
  SetController(controller, model.normalization_kgm2(), &r);
  r.closed_loop = AnalyzeDesignClosedLoop(plant, r.gains_report, controller);
  AddLoopMargins(plant, &r);
  RequireStableLoop(&r);

  // The re-check (design/recheck.h, computed for every start), never the
  // solver's code, decides.
  if (formulation) {
    // Feasible to 1e-6 (Nm, or in the damping ratio) counts as met.
    if (r.termination == DesignTermination::kConverged && r.constraint_violation > 1e-6) {
      r.termination = DesignTermination::kRecheckFailed;
      r.message += "; the re-check finds a constraint violation of " + std::to_string(r.constraint_violation);
    }
  }

  VerifyDesign(model, in, formulation ? &*formulation : nullptr, &r);
  r.success = r.termination == DesignTermination::kConverged;
  return r;
}

}  // namespace antenna
