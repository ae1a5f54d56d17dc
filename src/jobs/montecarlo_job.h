#ifndef ANTENNA_JOBS_MONTECARLO_JOB_H_
#define ANTENNA_JOBS_MONTECARLO_JOB_H_

// Job "montecarlo": one gain vector on every member of an uncertain model
// set (robust/uncertainty.h). Per member the closed-loop eigenvalues of the
// linearized plant at the pitch angle: stable?, the slowest decay rate
// -max Re lambda, the least damping ratio. The members run on a thread
// pool; member k depends only on (the spec, k), so the result is the same
// for any number of threads (design/robust.md).
//
// The controller is the physical one: the gains are converted to SI once,
// on the nominal model, and the same SI gains act on every member (a member
// with another mass per length has another m L^3, so the same report-unit
// gains would be another controller).

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/option_schema.h"
#include "core/run_control.h"
#include "design/closed_loop.h"
#include "jobs/response_job.h"
#include "model/antenna_model.h"
#include "robust/uncertainty.h"

namespace antenna {

enum class MonteCarloTermination {
  kCompleted,      ///< every member evaluated
  kMemberFailed,   ///< some member's closed loop could not be evaluated
  kTimeLimit,      ///< stopped by --time-limit
  kRequirementNotMet,  ///< completed, but montecarlo.require is not met
};
inline constexpr EnumNames<MonteCarloTermination, 4> kMonteCarloTerminationNames{{{
    {MonteCarloTermination::kCompleted, "completed"},
    {MonteCarloTermination::kMemberFailed, "member_failed"},
    {MonteCarloTermination::kTimeLimit, "time_limit"},
    {MonteCarloTermination::kRequirementNotMet, "requirement_not_met"},
}}};

/// What the controller must achieve over the model set (montecarlo.require;
/// each unset entry is not required). A run that misses one is a failure
/// (exit 3, termination requirement_not_met); a shard is judged only once
/// merged.
struct MonteCarloRequirement {
  std::optional<double> stable_fraction;      ///< at least this fraction stable, in (0, 1]
  std::optional<double> min_decay_rate_per_s;  ///< every member's slowest decay at least this, [0, 10]
  std::optional<double> max_peak_torque_Nm;    ///< every simulated member's peak at most this (needs simulation)
  bool any() const { return stable_fraction || min_decay_rate_per_s || max_peak_torque_Nm; }
};

/// The optional nonlinear check of every member (montecarlo.simulation):
/// the member's own bang-bang maneuver (30 Nm, 0 to the pitch angle) to its
/// last switch, then the nonlinear closed loop from that state with the
/// motor clipped at saturation_Nm.
struct MemberSimulationOptions {
  double horizon_s = 120.0;
  int output_points = 1201;
  double saturation_Nm = 30.0;
  IntegratorOptions integrator;
  /// Errors name the problem-file key (montecarlo.simulation.*) first.
  bool IsValid(std::string* error) const;
};

/// The scalar keys of `montecarlo.simulation:`, `montecarlo:` and
/// `montecarlo.require:` (core/option_schema.h).
const OptionSchema<MemberSimulationOptions>& MemberSimulationSchema();
const OptionSchema<MonteCarloRequirement>& MonteCarloRequirementSchema();

struct MonteCarloJobInput {
  double pitch_angle_rad = 1.5707963267948966;
  /// Unset: eigenvalues only.
  std::optional<MemberSimulationOptions> simulation;
  Vector8d gains = Vector8d::Zero();  ///< as given (montecarlo.gains.values)
  GainUnits gain_units = GainUnits::kReport;
  UncertaintySpec uncertainty;
  /// A member is stable if its slowest decay rate -max Re lambda exceeds
  /// this (montecarlo.stability_floor_per_s, [0, 1]; default 1e-6 1/s, a
  /// time constant of 11.6 days): a closed loop at 1e-7 1/s is marginal.
  double stability_floor_per_s = 1e-6;
  MonteCarloRequirement require;
  /// Threads (0: all cores), at most kMaxThreads.
  int threads = 0;
  static constexpr int kMaxThreads = 256;
  /// The members to evaluate, [first_member, end_member) (-1: to the last):
  /// a shard's or a rank's slice. Set by the kind (not from YAML).
  std::int64_t first_member = 0, end_member = -1;
  /// Set by the job runner (not from YAML).
  const RunControl* control = nullptr;

  /// Errors name the problem-file key (montecarlo.*, uncertainty.*) first.
  /// What needs the model (the gains' bound, the support of each
  /// parameter) is checked when the job runs (JobInputError).
  bool IsValid(std::string* error) const;
};
const OptionSchema<MonteCarloJobInput>& MonteCarloSchema();

/// One member's closed loop.
struct MemberOutcome {
  bool evaluated = false;    ///< false: no eigenvalues (model or eigensolver failed)
  bool stable = false;       ///< every Re lambda < -stability_floor_per_s
  double slowest_decay_rate_per_s = std::numeric_limits<double>::quiet_NaN();  ///< -max Re lambda
  /// min over the oscillatory modes of beta = -Re lambda / |lambda|; a
  /// closed loop whose modes are all real has 1.
  double least_damping_ratio = std::numeric_limits<double>::quiet_NaN();
  /// The nonlinear check (montecarlo.simulation): it ran and completed.
  bool simulated = false;
  double peak_torque_Nm = std::numeric_limits<double>::quiet_NaN();  ///< the motor's, clipped at saturation_Nm
  bool saturated = false;                                            ///< the motor hit its limit
  /// The dish angle's 1 % settling time; NaN if it does not settle in the horizon.
  double settling_time_s = std::numeric_limits<double>::quiet_NaN();
};

/// Order statistics of one per-member quantity over the evaluated members
/// (linear interpolation between order statistics, NumPy's default).
struct Percentiles {
  double min = 0.0, p1 = 0.0, p5 = 0.0, p50 = 0.0, p95 = 0.0, p99 = 0.0, max = 0.0;
};

struct MonteCarloJobResult {
  MonteCarloTermination termination = MonteCarloTermination::kCompleted;
  std::string message;
  ModelVariant variant = ModelVariant::kConsistent;
  Vector8d gains_si = Vector8d::Zero();
  Vector8d gains_report = Vector8d::Zero();  ///< on the nominal model
  MemberOutcome nominal;
  std::int64_t member_count = 0;             ///< in the whole set
  std::int64_t first_member = 0;             ///< members[i] is member first_member + i
  std::vector<MemberOutcome> members;        ///< the evaluated slice, by member index
  std::int64_t evaluated = 0, stable = 0;
  /// The stable fraction over the evaluated members and its 95 % Wilson
  /// score interval.
  double stable_fraction = 0.0, stable_fraction_lo = 0.0, stable_fraction_hi = 0.0;
  Percentiles decay, damping;
  /// Over the simulated members (montecarlo.simulation): the peak torque,
  /// the settling time (over those that settle), how many saturated or did
  /// not settle, and the simulation's wall time per member on one thread.
  bool simulation = false;  ///< montecarlo.simulation was given
  std::int64_t simulated = 0, saturated = 0, not_settled = 0;
  Percentiles peak_torque, settling_time;
  double simulation_s_per_member = 0.0;
  std::int64_t worst_member = -1;  ///< least slowest decay (the most unstable)
  int threads = 1;
  double wall_time_s = 0.0;
};

/// The statistics of `r->members` (evaluated, stable, the fraction and its
/// interval, percentiles, worst member, termination and message): what the
/// job does after the members, and what a merge or an MPI root does with
/// the members of every slice.
void SummarizeMembers(MonteCarloJobResult* r, bool simulated = false);

/// The slice [first, end) of shard `index` of `count` over n members: the
/// members in equal parts, the first n % count slices one longer.
void ShardSlice(std::int64_t n, int index, int count, std::int64_t* first, std::int64_t* end);

/// The closed loop of `gains_si` on one model (eigenvalues only).
MemberOutcome EvaluateMember(const AntennaModel& model, double pitch_angle_rad, const Vector8d& gains_si,
                             double stability_floor_per_s = 0.0);
/// The nonlinear check of one member (MemberSimulationOptions) into `m`;
/// false if the maneuver or the closed-loop run did not complete.
bool SimulateMember(const AntennaModel& model, double pitch_angle_rad, const Vector8d& gains_si,
                    const MemberSimulationOptions& options, const RunControl* control, MemberOutcome* m);

/// 95 % Wilson score interval of a binomial proportion k / n.
void WilsonInterval(std::int64_t k, std::int64_t n, double* lo, double* hi);
/// Percentiles of `values` (sorted in place).
Percentiles PercentilesOf(std::vector<double>* values);

/// Runs the members of `input.uncertainty` around `nominal` (variant
/// `variant`). Throws std::invalid_argument (message starting with the key)
/// for a spec the nominal model cannot take (UncertaintySpec::IsValidFor)
/// or gains out of range for it (GainsInSi): the kind checks both first.
MonteCarloJobResult RunMonteCarloJob(const SystemParameters& nominal, ModelVariant variant,
                                     const MonteCarloJobInput& input);

}  // namespace antenna

#endif  // ANTENNA_JOBS_MONTECARLO_JOB_H_
