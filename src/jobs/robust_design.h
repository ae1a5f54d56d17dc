#ifndef ANTENNA_JOBS_ROBUST_DESIGN_H_
#define ANTENNA_JOBS_ROBUST_DESIGN_H_

// The robust formulations of the design job (design/robust.md): one gain
// vector for a set of models, the multi-model tuning of MATLAB's systune.
//
//   design set   the nominal model (unless include_nominal is false), the
//                `models:` list (a variant and parameter values each), and
//                the members of `uncertainty:` as its sampling expands them
//                (corners, a grid, samples); each with its own post-maneuver
//                state (member_state own_maneuver) or the nominal one
//   formulation  design/formulation.h on every member at once: max_decay of
//                the worst member, min_norm and min_peak_torque with decay,
//                damping and torque on every member
//   refinement   search the uncertainty box for the member the design does
//                worst on: a pool of `search_samples` Latin-hypercube members
//                (prepared once: a member's post-maneuver state does not
//                depend on the gains), then BOBYQA (NLopt) from the worst of
//                them in the unit cube of the box; if that member falls short
//                of what the design set promises by more than `tolerance`
//                (MemberEvaluation::shortfall), add it (and the next worst of
//                the pool, up to members_per_iteration) and redesign from the
//                current gains; at most `iterations` times
//   check        the final gains on a dense Latin-hypercube sample of the box
//                (`check_samples`, its own seed): eigenvalues and the peak
//                torque from each member's own state
//
// Member k of the check, and every search candidate, is a function of the
// spec and its index alone, so the result is the same for any thread count.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/enum_names.h"
#include "core/option_schema.h"
#include "design/recheck.h"
#include "jobs/montecarlo_job.h"
#include "model/antenna_model.h"
#include "robust/loop_margins.h"
#include "robust/uncertainty.h"

namespace antenna {

/// Where a member's post-maneuver state comes from.
enum class MemberStateSource {
  kOwnManeuver,  ///< the member's own bang-bang maneuver (one nonlinear simulation each)
  kNominal,      ///< the nominal model's state (verification.initial_state) for every member
};
inline constexpr EnumNames<MemberStateSource, 2> kMemberStateSourceNames{{{
    {MemberStateSource::kOwnManeuver, "own_maneuver"},
    {MemberStateSource::kNominal, "nominal"},
}}};

/// One entry of `models:`.
struct ModelSetEntry {
  std::string name;
  std::optional<ModelVariant> variant;  ///< unset: the problem's variant
  /// ModelParameterFields() key -> SI value, set on the nominal parameters.
  std::vector<std::pair<std::string, double>> values;
  double weight = 1.0;  ///< FormulationMember::weight
};

/// What a robust design optimizes.
enum class RobustObjective {
  /// The worst member's objective (every member weighted: max_decay of the
  /// slowest member, min_peak_torque of the largest peak).
  kWorstCase,
  /// The nominal model's objective; every other member is a constraint
  /// member (FormulationMember::weight 0): stable to min_decay_rate_per_s
  /// and inside the torque limit from its own state.
  kNominal,
};
inline constexpr EnumNames<RobustObjective, 2> kRobustObjectiveNames{{{
    {RobustObjective::kWorstCase, "worst_case"},
    {RobustObjective::kNominal, "nominal"},
}}};

struct RobustDesignOptions {
  RobustObjective objective = RobustObjective::kWorstCase;
  /// The decay every constraint member must keep (objective nominal) [1/s];
  /// 0: stability only.
  double min_decay_rate_per_s = 0.0;
  std::vector<ModelSetEntry> models;
  std::optional<UncertaintySpec> uncertainty;
  bool include_nominal = true;
  MemberStateSource member_state = MemberStateSource::kOwnManeuver;
  /// Weight of the nominal and of the uncertainty's members.
  double nominal_weight = 1.0;
  /// Worst-case refinement (needs `uncertainty`): at most this many members
  /// added; 0: none.
  int refinement_iterations = 6;
  /// The search pool: Latin-hypercube members of the box (seed: design.seed),
  /// prepared once (own maneuvers) and searched at every iteration.
  int search_samples = 256;
  /// Members added per iteration: the worst found, then the next worst of
  /// the pool that are short by more than the tolerance.
  int members_per_iteration = 1;
  int local_evaluations = 60;     ///< BOBYQA evaluations from the worst candidate
  /// A member whose Shortfall exceeds this is added (relative: 1e-3 is a
  /// decay 0.1 % below the design's worst case, or 0.03 Nm over 30 Nm).
  double refinement_tolerance = 1e-3;
  /// Starts of each redesign: the current gains, then the first
  /// refinement_starts - 1 multi-start points.
  int refinement_starts = 4;
  /// Members of the final check (0: no check) and their seed.
  std::int64_t check_samples = 10000;
  std::uint64_t check_seed = 2;

  static constexpr int kMaxModels = 64;
  static constexpr int kMaxDesignMembers = 256;
  static constexpr int kMaxRefinementIterations = 50;
  static constexpr int kMaxSearchSamples = 100000;
  static constexpr int kMaxLocalEvaluations = 10000;

  /// Errors name the problem-file key (robust.*, models[i].*,
  /// uncertainty.*) first. What needs the nominal model is checked when the
  /// job runs.
  bool IsValid(std::string* error) const;
};
/// The scalar keys of `robust:` and of `robust.refinement:`
/// (core/option_schema.h).
const OptionSchema<RobustDesignOptions>& RobustOptionSchema();
const OptionSchema<RobustDesignOptions>& RobustRefinementSchema();

/// One member's closed loop at a gain vector, from its initial state.
struct MemberEvaluation {
  bool evaluated = false;  ///< false: no model, no maneuver or no eigenvalues
  std::string message;     ///< why not evaluated
  ClosedLoopReport closed_loop;
  double least_damping_ratio = 0.0;
  /// FinePeakTorque from the member's state (+infinity when it overflows).
  double peak_torque_Nm = 0.0;
  State initial_deviation{};
  /// How far the member falls short of the design (dimensionless, > 0:
  /// worse): the largest of
  ///   decay    (J - decay / w) / max(|J|, 1e-3)     (max_decay, J the design's worst case)
  ///            (sigma_c - decay) / 1e-3 [1/s]        (a constraint member, w = 0: its
  ///                                                   decay floor and u_max only)
  ///            (sigma_min - decay) / max(sigma_min, 1e-3)    (the others)
  ///   damping  (beta_min - beta) / beta_min                  (min_norm, min_peak_torque)
  ///   windows  (omega_min - omega) / omega_min, (omega - omega_max) / omega_max
  ///                                                          (min_norm, min_peak_torque)
  ///   torque   (peak - u_max) / u_max                        (min_norm, max_decay)
  ///            (w peak - J) / J                              (min_peak_torque)
  /// Each is its unit's RelativeShortfall (design/objective.h,
  /// design/constraint_block.h). An unevaluated or unstable member with an
  /// unbounded torque counts 1e3.
  double shortfall = 0.0;
};

/// A member of the design set, with its closed loop and margins at the design.
struct RobustMember {
  std::string origin;  ///< "nominal", "model NAME", "uncertainty K", "refinement K"
  ModelVariant variant = ModelVariant::kConsistent;
  SystemParameters parameters;
  /// The uncertain parameters' values (uncertainty members and refinement
  /// members, in the spec's order); empty for the others.
  std::vector<double> values;
  double weight = 1.0;
  MemberEvaluation at_design;
  LoopMargins margins;
};

struct RefinementStep {
  int iteration = 0;
  int members = 0;          ///< design-set size this design was made on
  double objective = 0.0;   ///< the design set's worst case (natural units)
  std::string termination;  ///< of that design (kDesignTerminationNames)
  int candidates = 0;       ///< members evaluated by the search
  double worst_shortfall = 0.0;
  std::vector<double> worst_values;
  bool added = false;
  int added_members = 0;
  double wall_time_s = 0.0;
};

struct DenseCheckMember {
  std::vector<double> values;
  bool evaluated = false, stable = false;
  double slowest_decay_rate_per_s = 0.0, least_damping_ratio = 0.0, peak_torque_Nm = 0.0, shortfall = 0.0;
};

struct DenseCheck {
  std::int64_t samples = 0, evaluated = 0, stable = 0, within_torque = 0;
  double stable_fraction = 0.0, stable_fraction_lo = 0.0, stable_fraction_hi = 0.0;
  /// Fraction of evaluated members with peak <= max_torque_Nm (1 + 1e-6).
  double within_torque_fraction = 0.0;
  Percentiles decay, damping, peak_torque;
  std::int64_t worst_decay_member = -1, worst_peak_member = -1;
  double max_shortfall = 0.0;
  std::vector<DenseCheckMember> members;
  double wall_time_s = 0.0;
};

struct RobustDesignResult {
  std::vector<RobustMember> members;  ///< the final design set
  std::vector<RefinementStep> refinement;
  /// The last search found no member short by more than the tolerance.
  bool refinement_converged = false;
  std::optional<DenseCheck> check;
  MemberStateSource member_state = MemberStateSource::kOwnManeuver;
  RobustObjective objective = RobustObjective::kWorstCase;
  std::vector<std::string> uncertain_keys;  ///< the spec's parameters, in order
};

}  // namespace antenna

#endif  // ANTENNA_JOBS_ROBUST_DESIGN_H_
