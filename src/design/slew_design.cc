#include "design/slew_design.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>

#include "core/parallel_for.h"
#include "design/nlp_solver.h"
#include "sim/torque_profile.h"

namespace antenna {

const OptionSchema<SlewDesignOptions>& SlewDesignOptionSchema() {
  using O = SlewDesignOptions;
  static const OptionSchema<O> schema = {
      IntegerOption("switches", &O::switches, 0, kMaxSwitchFractions,
                    "symmetric switch fractions of the slew (0: the bang-bang)"),
      IntegerOption("starts", &O::starts, 1, O::kMaxStarts, "COBYLA starts: start 0 evenly spaced, the others random"),
      NumberOption("window_s", &O::window_s, OpenClosed(0.0, 1000.0), "s", "the pointing error is held for this long"),
      NumberOption("window_delay_s", &O::window_delay_s, Closed(0.0, 1000.0), "s",
                   "the window starts this long after the slew ends"),
      NumberOption("margin", &O::margin, OpenClosed(0.0, 1.0), "", "the pointing error at most margin times the band"),
      IntegerOption("max_evaluations", &O::max_evaluations, 10, 100000, "per start and phase"),
      NumberOption("output_step_s", &O::output_step_s, OpenClosed(0.0, 1.0), "s", "sampling of the pointing error"),
      IntegerOption("threads", &O::threads, 0, 64, "threads for the starts", "all cores"),
  };
  return schema;
}

bool SlewDesignOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  std::string inner;
  if (!CheckOptions(SlewDesignOptionSchema(), *this, &inner)) return fail("design." + inner);
  if (stiffness_scalings.size() > static_cast<size_t>(kMaxStiffnessScalings))
    return fail("design.stiffness_scalings: at most " + std::to_string(kMaxStiffnessScalings) + " scalings");
  for (double f : stiffness_scalings)
    if (!(f >= 0.1 && f <= 10.0)) return fail("design.stiffness_scalings: each must be in [0.1, 10]");
  if (robust_correction && stiffness_scalings.empty())
    return fail("design.robust_correction: has no effect without design.stiffness_scalings (the models it corrects over)");
  if (!integrator.IsValid(&inner)) return fail("design.integrator." + inner);
  return true;
}

namespace {

// The variables: x = (s_1 .. s_k); the trim follows from each candidate's
// simulation (the final-angle correction in Constraint), bounded by
// kMaxAngleTrimRad.
constexpr double kMinGap = 1e-3;          // between switch fractions (0.15 s of a 146 s slew)
constexpr double kInvalidPenalty = 1e3;   // e_max / band of a candidate that is no profile
constexpr int kCorrectionPasses = 5;      // of the final-angle and rate correction

struct Evaluator {
  const std::vector<AntennaModel>* models;
  const SlewOptions* base;
  const SlewDesignOptions* options;
  int k;
  int evaluations = 0;
  bool has_cache = false;
  std::vector<double> cached_x;
  double cached_g = 0.0;
  double cached_trim_rad = 0.0;
  double last_trim_rad = 0.0;  ///< the trim of the last evaluation
  double cached_shift_s = 0.0;
  double last_shift_s = 0.0;   ///< its middle switch shift
  /// The last evaluation's e_max location and the window it reaches
  /// (SlewDesignStart::max_error_after_slew_s, within_bound_after_s).
  double last_worst_after_s = 0.0, cached_worst_after_s = 0.0;
  double last_within_after_s = -1.0, cached_within_after_s = -1.0;

  std::vector<double> Fractions(const std::vector<double>& x) const { return {x.begin(), x.begin() + k}; }

  // 0 for a profile, else how far from one (ordering, range, A > 0).
  double Invalidity(const std::vector<double>& x) const {
    double v = 0.0, lo = 0.0;
    for (int i = 0; i < k; ++i) {
      v += std::max(0.0, lo + (i == 0 ? 0.0 : kMinGap) - x[i]) + std::max(0.0, x[i] - (0.5 - kMinGap));
      lo = std::max(lo, x[i]);
    }
    if (v == 0.0 && !(SymmetricSwitchAngleFactor(Fractions(x)) > 0.0)) v = 1.0;
    return v;
  }

  // T of the profile; the trim's share (sqrt(1 + trim / angle), 1e-4
  // relative at the trims seen) is left out of the objective and kept in
  // the result.
  double Duration(const std::vector<double>& x, double trim_rad = 0.0) const {
    const double a = SymmetricSwitchAngleFactor(Fractions(x));
    const double inertia = models->front().RigidAntennaInertia();
    if (!(a > 0.0)) return std::numeric_limits<double>::infinity();
    return std::sqrt(inertia * (base->angle_rad + trim_rad) / (base->torque_Nm * a));
  }

  // e_max / band - margin over every model; throws TimeLimitReached.
  double Constraint(const std::vector<double>& x) {
    if (has_cache && x == cached_x) {
      last_trim_rad = cached_trim_rad;
      last_shift_s = cached_shift_s;
      last_worst_after_s = cached_worst_after_s;
      last_within_after_s = cached_within_after_s;
      return cached_g;
    }
    if (options->control && options->control->TimeUp()) throw TimeLimitReached{};
    ++evaluations;
    double g;
    const double invalid = Invalidity(x);
    if (invalid > 0.0) {
      g = kInvalidPenalty * (1.0 + invalid);
    } else {
      SlewOptions in = *base;
      in.profile = SlewProfileKind::kSymmetricSwitches;
      in.switch_fractions = Fractions(x);
      in.integrator = options->integrator;
      in.stiffness_scalings.clear();
      in.angle_trim_rad = 0.0;
      in.middle_shift_s = 0.0;
      SlewResult r;
      // The final-angle and final-rate correction on the nominal model: the
      // rigid mode's coordinate at the slew's end,
      //   eta0 = th3 + (M31 th1 + M32 th2 + M34 th4) / M33,
      // and its rate (the momentum e3^T M q' / M33) are where and how fast
      // the antenna moves once the flexible modes are gone (K e3 = 0 while
      // the gimbal spring is off, and the motor drives eta0 alone). The
      // angle trim moves eta0 onto the angle; the middle switch's shift
      // gives the rigid rate 2 M0 shift / I_A that cancels the rate the
      // nonlinear coupling (dT/dth3) leaves. kCorrectionPasses passes, each a
      // simulation of the slew on the nominal model.
      const double inertia = models->front().RigidAntennaInertia();
      // Robust option: the errors averaged over the models (the nominal
      // one and every stiffness scaling), so that one correction serves
      // them all; without it, the nominal model's.
      const size_t correcting = options->robust_correction ? models->size() : 1;
      for (int pass = 0; pass < kCorrectionPasses; ++pass) {
        BuildSlewProfile(models->front(), in, &r);  // the shaper too, if any
        in.horizon_s = r.slew_end_s + 1e-3;
        in.output_points = 2;
        in.gains_si.reset();  // the state at the slew's end only
        double angle_error = 0.0, rate_error = 0.0;
        bool completed = true;
        for (size_t mi = 0; mi < correcting && completed; ++mi) {
          const AntennaModel& model = (*models)[mi];
          SimulateSlew(model, in, &r);
          completed = r.simulation.integration.completed();
          if (!completed) break;
          const State& x = r.simulation.integration.x.back();
          const Eigen::Matrix4d m = model.MassMatrix(Eigen::Vector4d(x[0], x[1], x[2], x[3]));
          angle_error += x[2] + (m(2, 0) * x[0] + m(2, 1) * x[1] + m(2, 3) * x[3]) / m(2, 2) - in.angle_rad;
          rate_error += x[6] + (m(2, 0) * x[4] + m(2, 1) * x[5] + m(2, 3) * x[7]) / m(2, 2);
        }
        if (!completed) break;
        angle_error /= static_cast<double>(correcting);
        rate_error /= static_cast<double>(correcting);
        in.angle_trim_rad = std::clamp(in.angle_trim_rad - angle_error, -kMaxAngleTrimRad, kMaxAngleTrimRad);
        in.middle_shift_s = std::clamp(in.middle_shift_s - inertia * rate_error / (2.0 * in.torque_Nm),
                                       -kMaxMiddleShiftS, kMaxMiddleShiftS);
      }
      last_shift_s = in.middle_shift_s;
      last_trim_rad = in.angle_trim_rad;
      in.gains_si = base->gains_si;
      BuildSlewProfile(models->front(), in, &r);
      in.horizon_s = r.slew_end_s + options->window_delay_s + options->window_s;
      in.output_points = static_cast<int>(std::min(
          static_cast<double>(kMaxOutputPoints), std::ceil(in.horizon_s / options->output_step_s) + 1.0));
      // e_max over the window, and from when on (after the slew) the error
      // stays within the bound up to the window's end.
      const double bound = options->margin * base->band_rad;
      double worst = 0.0, worst_after = 0.0, within_after = 0.0;
      for (const AntennaModel& model : *models) {
        SimulateSlew(model, in, &r);
        const IntegrationResult& traj = r.simulation.integration;
        if (!traj.completed()) {
          worst = std::numeric_limits<double>::infinity();
          within_after = -1.0;
          break;
        }
        const double window_start = r.slew_end_s + options->window_delay_s;
        for (size_t i = 0; i < traj.t.size(); ++i) {
          if (traj.t[i] < r.slew_end_s) continue;
          const double e = std::abs(r.pointing_error_rad[i]);
          if (traj.t[i] >= window_start && e > worst) {
            worst = e;
            worst_after = traj.t[i] - r.slew_end_s;
          }
          if (e > bound) {
            // outside at this sample: within at the next one at best
            within_after = i + 1 < traj.t.size() ? std::max(within_after, traj.t[i + 1] - r.slew_end_s) : -1.0;
          }
        }
        if (within_after < 0.0) break;
      }
      last_worst_after_s = worst_after;
      last_within_after_s = within_after;
      g = std::isfinite(worst) ? worst / base->band_rad - options->margin : kInvalidPenalty;
    }
    has_cache = true;
    cached_x = x;
    cached_g = g;
    cached_trim_rad = last_trim_rad;
    cached_shift_s = last_shift_s;
    cached_worst_after_s = last_worst_after_s;
    cached_within_after_s = last_within_after_s;
    return g;
  }
};

// The ordering rows s_i + gap - s_{i+1} <= 0 into c[first..].
void OrderingRows(const double* x, int k, double* c) {
  for (int i = 0; i + 1 < k; ++i) c[i] = x[i] + kMinGap - x[i + 1];
}

// One COBYLA run through NlpSolver; false (with the message) if it failed
// other than at its rounding limit (whose point is kept).
bool RunCobyla(const NlpProblem& problem, const NlpOptions& options, std::vector<double>* x, std::string* message) {
  const NlpResult r = MakeNlpSolver("LN_COBYLA")->Solve(problem, *x, options);
  *x = r.x;
  if (r.ending == SolverEnding::kFailed && !r.roundoff_limited) {
    *message = "NLopt: " + r.termination;
    return false;
  }
  return true;
}

void SolveStart(const std::vector<AntennaModel>& models, const SlewOptions& base,
                const SlewDesignOptions& o, SlewDesignStart* st) {
  const auto t0 = std::chrono::steady_clock::now();
  const int k = o.switches, n = k;
  Evaluator ev{&models, &base, &o, k, 0, false, {}, 0.0};
  std::vector<double> lb(n, kMinGap), ub(n, 0.5 - kMinGap);
  std::vector<double> step(n, 0.01);
  std::vector<double> x = st->initial_fractions;
  auto finish = [&](SlewDesignTermination t, const std::string& message) {
    st->fractions = ev.Fractions(x);
    st->angle_trim_rad = ev.last_trim_rad;
    st->middle_shift_s = ev.last_shift_s;
    st->slew_end_s = ev.Duration(x, ev.last_trim_rad);
    st->max_error_after_slew_s = ev.last_worst_after_s;
    st->within_bound_after_s = ev.last_within_after_s;
    st->termination = t;
    st->message = message;
    st->evaluations = ev.evaluations;
    st->wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  try {
    std::string message;
    if (k == 0) {
      // Nothing to optimize: the (shaped) bang-bang with its final-angle
      // correction.
      st->max_pointing_error_rad = (ev.Constraint(x) + o.margin) * base.band_rad;
      return finish(ev.Constraint(x) > 0.0 ? SlewDesignTermination::kInfeasible : SlewDesignTermination::kConverged,
                    ev.Constraint(x) > 0.0 ? "the pointing error after the slew is " +
                                                 std::to_string(st->max_pointing_error_rad * 1e6) + " urad"
                                           : "");
    }
    // Phase A: into the feasible set (e_max - margin band down to 0).
    {
      NlpProblem a;
      a.variables = n;
      a.lower = lb;
      a.upper = ub;
      a.objective = [&](const double* xx, double*) { return ev.Constraint(std::vector<double>(xx, xx + n)); };
      a.inequalities = std::max(0, k - 1);
      a.constraints = [k](const double* xx, double* c, double*) { OrderingRows(xx, k, c); };
      NlpOptions ao;
      ao.stop_value = 0.0;
      ao.max_evaluations = o.max_evaluations;
      ao.xtol_rel = 1e-8;
      ao.initial_step = step;
      if (!RunCobyla(a, ao, &x, &message)) return finish(SlewDesignTermination::kSolverFailed, message);
    }
    st->max_pointing_error_rad = (ev.Constraint(x) + o.margin) * base.band_rad;
    if (ev.Constraint(x) > 0.0)
      return finish(SlewDesignTermination::kInfeasible,
                    "phase 1 ended with the pointing error at " +
                        std::to_string(st->max_pointing_error_rad * 1e6) + " urad after the slew");
    // Phase B: the shortest slew inside it.
    {
      NlpProblem b;
      b.variables = n;
      b.lower = lb;
      b.upper = ub;
      b.objective = [&](const double* xx, double*) {
        const double t = ev.Duration(std::vector<double>(xx, xx + n));
        return std::isfinite(t) ? t : 1e9;
      };
      // Row 0: e_max <= margin band; then the ordering rows.
      b.inequalities = 1 + std::max(0, k - 1);
      b.constraints = [&, k](const double* xx, double* c, double*) {
        c[0] = ev.Constraint(std::vector<double>(xx, xx + n));
        OrderingRows(xx, k, c + 1);
      };
      NlpOptions bo;
      bo.max_evaluations = o.max_evaluations;
      bo.xtol_rel = 1e-8;
      bo.initial_step = step;
      for (double& s : bo.initial_step) s *= 0.2;
      const std::vector<double> feasible = x;
      if (!RunCobyla(b, bo, &x, &message)) return finish(SlewDesignTermination::kSolverFailed, message);
      // COBYLA may end at an infeasible point; keep the last feasible one then.
      if (ev.Constraint(x) > 0.0 || ev.Invalidity(x) > 0.0) x = feasible;
    }
    st->max_pointing_error_rad = (ev.Constraint(x) + o.margin) * base.band_rad;
    finish(SlewDesignTermination::kConverged, "");
  } catch (const TimeLimitReached&) {
    finish(SlewDesignTermination::kTimeLimit, "the time limit was reached");
  }
}

// The linear residual of each flexible mode (omega_j at the final pitch) of
// the antisymmetric profile: the mode's response to u after the slew is
// proportional to S_j = int_0^T/2 u(T/2 + tau) sin(omega_j tau) dtau (the
// cosine part vanishes by antisymmetry), in units of M0 / omega_j:
//   S_j = -sum_segments sign (cos(omega (T/2 - b)) - cos(omega (T/2 - a))).
struct LinearResidual {
  std::vector<double> omegas;
  double inertia, angle, torque;
  double Value(const std::vector<double>& f) const {
    const double a = SymmetricSwitchAngleFactor(f);
    if (!(a > 0.0)) return 1e6;
    const double total = std::sqrt(inertia * angle / (torque * a)), half = 0.5 * total;
    double sum = 0.0;
    for (double w : omegas) {
      double r = 0.0, start = 0.0, sign = 1.0;
      for (size_t i = 0; i <= f.size(); ++i) {
        const double end = (i < f.size() ? f[i] : 0.5) * total;
        r -= sign * (std::cos(w * (half - end)) - std::cos(w * (half - start)));
        start = end;
        sign = -sign;
      }
      sum += r * r;
    }
    return sum;
  }
};

double LinearObjective(const LinearResidual& lr, const std::vector<double>& x) {
  for (size_t i = 0; i < x.size(); ++i)
    if (!(x[i] > (i == 0 ? 0.0 : x[i - 1]) && x[i] < 0.5)) return 1e6;
  return lr.Value(x);
}

// Starting fractions from the linear residual: `tries` seeded random starts
// minimized by COBYLA (analytic, microseconds each), the solutions with
// every residual cancelled (sum S_j^2 < 1e-8) ordered by T, distinct ones
// (fractions 1e-3 apart) first; padded with random starts if too few.
std::vector<std::vector<double>> LinearStarts(const LinearResidual& lr, int k, int wanted, unsigned seed,
                                              const RunControl* control) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.01, 0.49);
  struct Found {
    double t;
    std::vector<double> f;
  };
  std::vector<Found> found;
  auto random_start = [&] {
    std::vector<double> f;
    do {
      f.clear();
      for (int i = 0; i < k; ++i) f.push_back(u(rng));
      std::sort(f.begin(), f.end());
    } while (std::adjacent_find(f.begin(), f.end(), [](double a, double b) { return b - a < 0.005; }) != f.end() ||
             !(SymmetricSwitchAngleFactor(f) > 0.05));
    return f;
  };
  NlpProblem problem;
  problem.variables = k;
  problem.lower.assign(k, kMinGap);
  problem.upper.assign(k, 0.5 - kMinGap);
  problem.objective = [&lr, k](const double* x, double*) { return LinearObjective(lr, std::vector<double>(x, x + k)); };
  problem.inequalities = std::max(0, k - 1);
  problem.constraints = [k](const double* x, double* c, double*) { OrderingRows(x, k, c); };
  NlpOptions options;
  options.max_evaluations = 2000;
  options.xtol_rel = 1e-12;
  options.initial_step.assign(k, 0.01);
  const std::unique_ptr<NlpSolver> cobyla = MakeNlpSolver("LN_COBYLA");
  const int tries = 200 * k;
  for (int t = 0; t < tries; ++t) {
    if (control && control->TimeUp()) break;  // the starts then end time_limit at once
    const NlpResult r = cobyla->Solve(problem, random_start(), options);
    if (r.ending == SolverEnding::kFailed) continue;  // NLopt's failure codes, its rounding limit included
    const std::vector<double>& x = r.x;
    const double f = r.objective;
    if (f < 1e-8 && SymmetricSwitchAngleFactor(x) > 0.0)
      found.push_back({std::sqrt(lr.inertia * lr.angle / (lr.torque * SymmetricSwitchAngleFactor(x))), x});
  }
  std::sort(found.begin(), found.end(), [](const Found& a, const Found& b) { return a.t < b.t; });
  std::vector<std::vector<double>> out;
  for (const Found& c : found) {
    if (static_cast<int>(out.size()) >= wanted) break;
    bool distinct = true;
    for (const auto& o : out) {
      double d = 0.0;
      for (int i = 0; i < k; ++i) d = std::max(d, std::abs(o[i] - c.f[i]));
      distinct = distinct && d > 1e-3;
    }
    if (distinct) out.push_back(c.f);
  }
  while (static_cast<int>(out.size()) < wanted) out.push_back(random_start());
  return out;
}

}  // namespace

SlewDesignResult DesignSymmetricSlew(const AntennaModel& model, const SlewOptions& base,
                                     const SlewDesignOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string error;
  if (!o.IsValid(&error)) throw std::invalid_argument(error);
  if (!base.IsValid(&error)) throw std::invalid_argument(error);
  std::vector<AntennaModel> models{model};
  for (double f : o.stiffness_scalings) models.push_back(ScaledStiffnessModel(model, f));

  SlewDesignResult result;
  result.starts.resize(o.starts);
  // The linear model's modes at the final pitch give the starts: the
  // shortest profiles that cancel the lowest `switches` modes' residuals.
  LinearResidual lr{{}, model.RigidAntennaInertia(), base.angle_rad, base.torque_Nm};
  {
    SlewResult modes;
    BuildSlewProfile(model, base, &modes);
    for (size_t j = 0; j < modes.mode_frequencies_rad_s.size() && static_cast<int>(j) < o.switches; ++j)
      lr.omegas.push_back(modes.mode_frequencies_rad_s[j]);
  }
  const std::vector<std::vector<double>> initial =
      o.switches == 0 ? std::vector<std::vector<double>>(o.starts) : LinearStarts(lr, o.switches, o.starts, o.seed, o.control);
  for (int s = 0; s < o.starts; ++s) result.starts[s].initial_fractions = initial[s];
  // Every start runs (each ends time_limit by itself at the limit).
  RunControl::Progress progress(o.control, "slew design starts", o.starts, "starts");
  ParallelForOptions parallel;
  parallel.threads = o.threads;
  parallel.progress = &progress;
  ParallelFor(o.starts, parallel,
              [&](std::int64_t k) { SolveStart(models, base, o, &result.starts[static_cast<size_t>(k)]); });
  for (int s = 0; s < o.starts; ++s) {
    const SlewDesignStart& st = result.starts[s];
    result.evaluations += st.evaluations;
    if (st.termination == SlewDesignTermination::kInfeasible &&
        (result.least_error_start < 0 ||
         st.max_pointing_error_rad < result.starts[result.least_error_start].max_pointing_error_rad))
      result.least_error_start = s;
    if (st.termination != SlewDesignTermination::kConverged) continue;
    if (result.best_start < 0 || st.slew_end_s < result.starts[result.best_start].slew_end_s) result.best_start = s;
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace antenna
