#ifndef ANTENNA_DESIGN_FORMULATION_OPTIONS_H_
#define ANTENNA_DESIGN_FORMULATION_OPTIONS_H_

// The options of a gain formulation (design/formulation.h) and its members:
// what every objective (design/objective.h) and constraint block
// (design/constraint_block.h) reads. The keys are those of the problem
// file's `design:` section; which of them a method reads is declared by its
// objective and blocks (FormulationKeys in design/formulation_registry.h).

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/option_schema.h"
#include "design/closed_loop.h"
#include "design/controller_options.h"
#include "linear/state_space.h"

namespace antenna {

/// How |u(t)| <= U on [0, T] becomes constraint rows.
enum class TorqueConstraint {
  /// Local reduction (design/torque_peaks.h): one row per local maximum of
  /// |u(t)|, refined to the exact peak time, at most max_peaks rows.
  kLocalReduction,
  /// One row per sample and sign (2 x samples rows), the limit lowered by
  /// cos(w_max h / 2) so that it also holds between the samples.
  kSampled,
  /// One row: the Kreisselmeier-Steinhauser aggregate of the local-reduction
  /// rows p_k, KS = max p + (1/rho) log sum exp(rho (p_k - max p)): smooth
  /// where peaks cross, and above max p by at most log(rows)/rho.
  kAggregated,
};
inline constexpr EnumNames<TorqueConstraint, 3> kTorqueConstraintNames{{{
    {TorqueConstraint::kLocalReduction, "local_reduction"},
    {TorqueConstraint::kSampled, "sampled"},
    {TorqueConstraint::kAggregated, "aggregated"},
}}};

struct FormulationOptions {
  /// The objective by its registry name (design/formulation_registry.h):
  /// min_norm, max_decay, min_peak_torque; the design job sets it from
  /// design.method.
  std::string objective = "min_norm";
  /// The controller structure whose parameters are the variables
  /// (design.controller, design/controller_registry.h).
  ControllerOptions controller;
  double min_damping_ratio = 0.1;      ///< beta_min
  /// sigma_min (min_norm, min_peak_torque): every eigenvalue has
  /// Re lambda <= -sigma_min, so that a mode that turned real (beta = 1 by
  /// definition) still decays. 0.01 1/s: 1/e in 100 s, below the 0.024 1/s
  /// that 10 % damping gives the slowest mode.
  double min_decay_rate_per_s = 0.01;
  double max_torque_Nm = 30.0;         ///< u_max
  Vector8d reference_gains = Vector8d::Zero();  ///< g_ref (min_norm)
  Vector8d weights = Vector8d::Ones();          ///< W = diag (min_norm)
  double horizon_s = 120.0;            ///< T
  /// n_t torque samples on [0, T] (the local-reduction coarse grid): 0.05 s
  /// apart by default, 8 per period of the fastest mode (15 rad/s); the
  /// re-check looks 10 times finer.
  int samples = 2401;
  Vector8d initial_deviation = Vector8d::Zero();  ///< z0 (th3 - alpha)
  /// |g_i| <= gain_bound * max_j |g_start_j| (report units): a documented
  /// choice of the search box (10: ten times the start), see
  /// design/gain-design.md for what a wider box buys.
  double gain_bound = 10.0;
  /// Optional windows on the damped frequencies of the 4 modes [rad/s]
  /// (min_norm and min_peak_torque); 0 and infinity mean no window.
  std::array<double, 4> omega_min_rad_s{0.0, 0.0, 0.0, 0.0};
  std::array<double, 4> omega_max_rad_s{kNoLimit, kNoLimit, kNoLimit, kNoLimit};
  static constexpr double kNoLimit = std::numeric_limits<double>::infinity();
  /// Extra factor on the torque limit (<= 1); the design job lowers it when
  /// the re-check finds a peak above the limit between the samples.
  double torque_limit_factor = 1.0;
  TorqueConstraint torque_constraint = TorqueConstraint::kLocalReduction;
  /// Local reduction: at most this many peak rows (the largest |u| first).
  int max_peaks = 40;
  /// Blocks added to the objective's own (design.constraints), by registry
  /// name, each once and none of the objective's: e.g. [bandwidth].
  std::vector<std::string> constraints;
  /// omega_max of the bandwidth block: |lambda_k| <= omega_max [rad/s]; in
  /// (0, 1e4] when the block is used.
  double max_natural_frequency_rad_s = kNoLimit;
  /// epsilon of the smoothed_decay block (max_smoothed_decay): the smoothed
  /// abscissa is the s where integral |exp((A_cl - s I) t)|_F^2 dt =
  /// 1 / epsilon [s]; smaller is nearer the spectral abscissa and less
  /// smooth. In (0, 1] 1/s; the default (1e-5) and the gaps of others are
  /// measured in design/gain-design.md.
  double smoothing_epsilon_per_s = 1e-5;
  /// rho of the aggregated form (in units of 1 / log(|u| / u_max)): two
  /// equal peaks are held 100 log(2) / rho % below the limit (0.35 % at 200).
  double aggregation_rho = 200.0;

  static constexpr double kMaxHorizonS = 1e4;  ///< bound on horizon_s
  static constexpr int kMaxSamples = 20001;    ///< bound on samples
  /// Errors name the problem-file key (in `design:`) first: the schema's
  /// bounds (FormulationOptionSchema), then the keys that depend on others.
  bool IsValid(std::string* error) const;
};

/// The scalar keys of `design:` that a formulation reads, with their ranges
/// (core/option_schema.h): IsValid, the reader, the summary's options and
/// the bounds table of design/inputs.md. Which of them a method reads is
/// FormulationKeys.
const OptionSchema<FormulationOptions>& FormulationOptionSchema();

/// One model of a multi-model (robust) design. Its rows are the
/// formulation's blocks on this plant, from its own post-maneuver state; the
/// gains are the same physical controller on every member, so every
/// member's plant uses the nominal model's m L^3 (`normalization_kgm2`) and
/// g is in the nominal model's report units.
struct FormulationMember {
  DesignPlant plant;
  Vector8d initial_deviation = Vector8d::Zero();  ///< z0 of this member (th3 - alpha)
  /// w on the epigraph variable: max_decay asks Re lambda + w s <= 0 of
  /// this member (w < 1 asks it less decay), min_peak_torque w |u| <= s u_max.
  /// w = 0 makes a constraint member: it takes no part in the objective and
  /// carries only the blocks that hold on constraint members (decay with
  /// Re lambda + constraint_decay_rate_per_s <= 0, and |u| <= u_max; no
  /// damping or window rows), whatever the objective. min_norm uses w only
  /// to tell the two apart.
  double weight = 1.0;
  /// sigma of a constraint member (w = 0); 0 asks stability only.
  double constraint_decay_rate_per_s = 0.0;
};

/// A member's closed loop with the formulation's controller structure
/// (GainStructure::Loop) and its initial state (z0, 0): the controller's
/// states start at 0 when the loop closes (a roll-off's u(0) = 0, a soft
/// start; a filter that ran through the slew would start at y(0), and its
/// torque peak can be twice as high: tests/fe_design_test.cc). What the
/// blocks and the objectives evaluate, built by GainFormulation once per
/// member.
struct MemberLoop {
  OutputFeedbackLoop loop;
  Eigen::VectorXd initial_state;
  /// The loop is the 4-DOF plant's (FormulationMember::plant): a structure
  /// without states then takes the fixed-size 8-state sensitivities.
  bool design_plant = true;
};

/// One model of a design on a plant of any size (the FE mast on r modes,
/// fe/fe_analysis.h FeModalSystem): the motor torque one of its inputs, the
/// structure's measurements among its outputs by name. Weight and
/// constraint decay as FormulationMember's.
struct SystemMember {
  StateSpaceSystem plant;
  Eigen::VectorXd initial_state;  ///< x0 of the plant (its states), e.g. after the slew
  double weight = 1.0;
  double constraint_decay_rate_per_s = 0.0;
};

}  // namespace antenna

#endif  // ANTENNA_DESIGN_FORMULATION_OPTIONS_H_
