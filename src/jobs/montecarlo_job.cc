#include "jobs/montecarlo_job.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <thread>

#include "core/parallel_for.h"
#include "linear/eigen_analysis.h"
#include "jobs/maneuver_job.h"
#include "linear/linearization.h"

namespace antenna {

const OptionSchema<MemberSimulationOptions>& MemberSimulationSchema() {
  using O = MemberSimulationOptions;
  static const OptionSchema<O> schema = {
      NumberOption("horizon_s", &O::horizon_s, OpenClosed(0.0, kMaxSimulatedTimeS), "s",
                   "each member's maneuver, then the closed loop for this long"),
      IntegerOption("output_points", &O::output_points, 2, kMaxOutputPoints, "samples of each member's run"),
      NumberOption("saturation_Nm", &O::saturation_Nm, OpenClosed(0.0, kMaxTorqueNm), "Nm",
                   "the motor clips here"),
  };
  return schema;
}

const OptionSchema<MonteCarloJobInput>& MonteCarloSchema() {
  using O = MonteCarloJobInput;
  static const OptionSchema<O> schema = {
      NumberOption("stability_floor_per_s", &O::stability_floor_per_s, Closed(0.0, 1.0), "1/s",
                   "a member is stable if its slowest decay rate exceeds this"),
      IntegerOption("threads", &O::threads, 0, O::kMaxThreads, "threads for the members", "all cores"),
  };
  return schema;
}

const OptionSchema<MonteCarloRequirement>& MonteCarloRequirementSchema() {
  using O = MonteCarloRequirement;
  static const OptionSchema<O> schema = {
      OptionalNumberOption("stable_fraction", &O::stable_fraction, OpenClosed(0.0, 1.0), "",
                           "at least this fraction of the members stable"),
      OptionalNumberOption("min_decay_rate_per_s", &O::min_decay_rate_per_s, Closed(0.0, 10.0), "1/s",
                           "every member's slowest decay at least this"),
      OptionalNumberOption("max_peak_torque_Nm", &O::max_peak_torque_Nm, OpenClosed(0.0, kMaxTorqueNm), "Nm",
                           "every simulated member's peak torque at most this (needs simulation)"),
  };
  return schema;
}

bool MemberSimulationOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  std::string inner;
  if (!CheckOptions(MemberSimulationSchema(), *this, &inner)) return fail("montecarlo.simulation." + inner);
  if (!integrator.IsValid(&inner)) return fail("integrator." + inner);
  return true;
}

bool MonteCarloJobInput::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (!std::isfinite(pitch_angle_rad) || std::abs(pitch_angle_rad) > 2.0 * 3.141592653589793) {
    return fail("montecarlo.pitch_angle_deg: must be finite, |alpha| <= 360 deg");
  }
  if (!gains.allFinite()) return fail("montecarlo.gains.values: must be finite");
  std::string inner;
  if (!CheckOptions(MonteCarloSchema(), *this, &inner)) return fail("montecarlo." + inner);
  if (!CheckOptions(MonteCarloRequirementSchema(), require, &inner)) return fail("montecarlo.require." + inner);
  if (require.max_peak_torque_Nm && !simulation) {
    return fail("montecarlo.require.max_peak_torque_Nm: needs montecarlo.simulation (the peaks come from it)");
  }
  if (first_member < 0 || (end_member >= 0 && end_member < first_member)) {
    return fail("montecarlo: the member slice must have 0 <= first <= end");
  }
  std::string why;
  if (!uncertainty.IsValid(&why)) return fail("uncertainty." + why);
  if (simulation) {
    if (!(pitch_angle_rad > 0.0)) {
      return fail("montecarlo.pitch_angle_deg: the simulation slews from 0 to the pitch angle, which must be positive");
    }
    if (!simulation->IsValid(&why)) return fail(why);
  }
  return true;
}

bool SimulateMember(const AntennaModel& model, double pitch_angle_rad, const Vector8d& gains_si,
                    const MemberSimulationOptions& o, const RunControl* control, MemberOutcome* m) {
  ManeuverJobInput maneuver;
  maneuver.profile.angle_rad = pitch_angle_rad;
  maneuver.free_time_s = 0.0;
  maneuver.output_points = 2;
  maneuver.integrator = o.integrator;
  maneuver.integrator.control = control;
  const ManeuverJobResult man = RunManeuverJob(model, maneuver);
  if (!man.at_tau2 || !man.simulation.integration.completed()) return false;
  ResponseJobInput check;
  check.plant = ResponseJobInput::Plant::kNonlinear;
  check.pitch_angle_rad = pitch_angle_rad;
  check.initial_deviation = *man.at_tau2;
  check.initial_deviation[2] -= pitch_angle_rad;
  check.horizon_s = o.horizon_s;
  check.output_points = o.output_points;
  check.integrator = o.integrator;
  check.integrator.control = control;
  check.gains_si = gains_si;
  check.saturation_Nm = o.saturation_Nm;
  const ResponseJobResult r = RunResponseJob(model, check);
  if (!r.completed()) return false;
  m->simulated = true;
  m->peak_torque_Nm = r.peak_torque_Nm;
  m->saturated = r.saturated;
  m->settling_time_s = r.settling_time_s >= 0.0 ? r.settling_time_s : std::numeric_limits<double>::quiet_NaN();
  return true;
}

MemberOutcome EvaluateMember(const AntennaModel& model, double pitch_angle_rad, const Vector8d& gains_si,
                             double stability_floor_per_s) {
  MemberOutcome m;
  const DesignPlant plant{Linearize(model, pitch_angle_rad), model.normalization_kgm2()};
  const Eigen::Matrix<std::complex<double>, 8, 1> l =
      ClosedLoopEigenvalues(plant, gains_si / model.normalization_kgm2());
  if (!l.allFinite()) return m;
  m.evaluated = true;
  const double abscissa = l.real().maxCoeff();
  m.stable = abscissa < -stability_floor_per_s;
  m.slowest_decay_rate_per_s = -abscissa;
  m.least_damping_ratio = LeastDampingRatio(l);
  return m;
}

void WilsonInterval(std::int64_t k, std::int64_t n, double* lo, double* hi) {
  if (n <= 0) {
    *lo = 0.0;
    *hi = 1.0;
    return;
  }
  constexpr double z = 1.959963984540054;  // the 97.5 % normal quantile
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn;
  const double denominator = 1.0 + z * z / nn;
  const double centre = (p + z * z / (2.0 * nn)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z * z / (4.0 * nn * nn)) / denominator;
  *lo = std::max(0.0, centre - half);
  *hi = std::min(1.0, centre + half);
}

Percentiles PercentilesOf(std::vector<double>* values) {
  Percentiles p;
  if (values->empty()) return p;
  std::sort(values->begin(), values->end());
  const auto at = [&](double q) {  // NumPy's "linear": position q (n - 1)
    const double pos = q * static_cast<double>(values->size() - 1);
    const size_t i = static_cast<size_t>(std::floor(pos));
    const double f = pos - static_cast<double>(i);
    return i + 1 < values->size() ? (*values)[i] + f * ((*values)[i + 1] - (*values)[i]) : (*values)[i];
  };
  p.min = values->front();
  p.p1 = at(0.01);
  p.p5 = at(0.05);
  p.p50 = at(0.5);
  p.p95 = at(0.95);
  p.p99 = at(0.99);
  p.max = values->back();
  return p;
}

MonteCarloJobResult RunMonteCarloJob(const SystemParameters& nominal, ModelVariant variant,
                                     const MonteCarloJobInput& input) {
  std::string error;
  if (!input.IsValid(&error)) throw std::invalid_argument(error);
  const auto start = std::chrono::steady_clock::now();
  MonteCarloJobResult r;
  r.variant = variant;
  const AntennaModel nominal_model(nominal, variant);
  if (!GainsInSi(nominal_model, input.gains, input.gain_units, &r.gains_si, &error)) {
    throw std::invalid_argument("montecarlo.gains.values: " + error);
  }
  r.gains_report = r.gains_si / nominal_model.normalization_kgm2();
  const MemberSampler sampler(input.uncertainty, nominal);  // throws if not IsValidFor(nominal)
  r.nominal = EvaluateMember(nominal_model, input.pitch_angle_rad, r.gains_si, input.stability_floor_per_s);

  const std::int64_t total = sampler.size();
  r.member_count = total;
  r.simulation = input.simulation.has_value();
  const std::int64_t first = std::min(input.first_member, total);
  const std::int64_t last = input.end_member < 0 ? total : std::min(input.end_member, total);
  r.first_member = first;
  const std::int64_t n = std::max<std::int64_t>(0, last - first);
  r.members.assign(static_cast<size_t>(n), MemberOutcome{});
  // Members in chunks of 256 (about 2.5 ms of eigenvalues) on the pool;
  // each member writes only its own slot, so the result does not depend on
  // the thread count.
  constexpr std::int64_t kChunk = 256;
  r.threads = ParallelThreads(input.threads, (n + kChunk - 1) / kChunk);
  std::atomic<long long> simulation_ns{0};
  RunControl::Progress progress(input.control, "members", static_cast<double>(n), "members");
  ParallelForOptions parallel;
  parallel.threads = input.threads;
  parallel.chunk = kChunk;
  parallel.control = input.control;
  parallel.progress = &progress;
  const bool finished = ParallelFor(n, parallel, [&](std::int64_t i) {
    try {
      const AntennaModel model(sampler.Member(first + i), variant);
      MemberOutcome& m = r.members[static_cast<size_t>(i)];
      m = EvaluateMember(model, input.pitch_angle_rad, r.gains_si, input.stability_floor_per_s);
      if (input.simulation && m.evaluated) {
        const auto t0 = std::chrono::steady_clock::now();
        SimulateMember(model, input.pitch_angle_rad, r.gains_si, *input.simulation, input.control, &m);
        simulation_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
      }
    } catch (const std::exception&) {
      // A member whose model or eigensolution fails stays unevaluated.
    }
  });
  const bool time_up = !finished;
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (time_up || (input.control && input.control->TimeUp())) {
    r.termination = MonteCarloTermination::kTimeLimit;
    r.message = "the time limit passed before every member was evaluated";
    return r;
  }
  if (input.simulation && n > 0) r.simulation_s_per_member = 1e-9 * static_cast<double>(simulation_ns.load()) / n;
  SummarizeMembers(&r, input.simulation.has_value());
  return r;
}

void ShardSlice(std::int64_t n, int index, int count, std::int64_t* first, std::int64_t* end) {
  const std::int64_t base = n / count, extra = n % count;
  *first = index * base + std::min<std::int64_t>(index, extra);
  *end = *first + base + (index < extra ? 1 : 0);
}

void SummarizeMembers(MonteCarloJobResult* result, bool simulated) {
  MonteCarloJobResult& r = *result;
  const std::int64_t n = static_cast<std::int64_t>(r.members.size());
  r.evaluated = r.stable = 0;
  r.worst_member = -1;
  std::vector<double> decay, damping;
  decay.reserve(static_cast<size_t>(n));
  damping.reserve(static_cast<size_t>(n));
  double worst = std::numeric_limits<double>::infinity();
  for (std::int64_t k = 0; k < n; ++k) {
    const MemberOutcome& m = r.members[static_cast<size_t>(k)];
    if (!m.evaluated) continue;
    ++r.evaluated;
    r.stable += m.stable;
    decay.push_back(m.slowest_decay_rate_per_s);
    damping.push_back(m.least_damping_ratio);
    if (m.slowest_decay_rate_per_s < worst) {
      worst = m.slowest_decay_rate_per_s;
      r.worst_member = r.first_member + k;
    }
  }
  r.stable_fraction = r.evaluated > 0 ? static_cast<double>(r.stable) / static_cast<double>(r.evaluated) : 0.0;
  WilsonInterval(r.stable, r.evaluated, &r.stable_fraction_lo, &r.stable_fraction_hi);
  r.decay = PercentilesOf(&decay);
  r.damping = PercentilesOf(&damping);
  std::vector<double> peak, settle;
  r.simulated = r.saturated = r.not_settled = 0;
  for (const MemberOutcome& m : r.members) {
    if (!m.simulated) continue;
    ++r.simulated;
    r.saturated += m.saturated;
    peak.push_back(m.peak_torque_Nm);
    if (std::isnan(m.settling_time_s)) {
      ++r.not_settled;
    } else {
      settle.push_back(m.settling_time_s);
    }
  }
  r.peak_torque = PercentilesOf(&peak);
  r.settling_time = PercentilesOf(&settle);
  if (simulated && r.simulated < r.evaluated) {
    r.termination = MonteCarloTermination::kMemberFailed;
    r.message = std::to_string(r.evaluated - r.simulated) + " of " + std::to_string(n) +
                " members' maneuver or nonlinear closed loop did not complete";
    return;
  }
  if (r.evaluated < n) {
    r.termination = MonteCarloTermination::kMemberFailed;
    r.message = std::to_string(n - r.evaluated) + " of " + std::to_string(n) +
                " members could not be evaluated (no model or no eigenvalues)";
  } else {
    r.termination = MonteCarloTermination::kCompleted;
    r.message = "all " + std::to_string(n) + " members evaluated";
  }
}

}  // namespace antenna
