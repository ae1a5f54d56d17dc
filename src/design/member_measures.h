#ifndef ANTENNA_DESIGN_MEMBER_MEASURES_H_
#define ANTENNA_DESIGN_MEMBER_MEASURES_H_

// Closed-loop measures of one gain vector on one plant, recomputed from
// scratch (never taken from a solver): what the re-check (design/recheck.h)
// and the robust check give to each objective and constraint block.

#include <complex>
#include <vector>

#include "design/closed_loop.h"
#include "design/formulation_options.h"

namespace antenna {

/// A loop is stable when every eigenvalue has Re lambda < -1e-6 1/s: a
/// slower decay (a time constant of over 11 days) is rounding away from the
/// imaginary axis, not damping (the Monte Carlo's default
/// stability_floor_per_s is the same number).
inline constexpr double kStabilityFloorPerS = 1e-6;

/// Closed-loop figures of merit of one gain vector (of one loop at p).
struct ClosedLoopReport {
  std::vector<std::complex<double>> eigenvalues;  ///< all N (8 for the state feedback), sorted
  std::vector<double> omega_rad_s;     ///< the modes (4 for the state feedback), ascending
  std::vector<double> damping_ratios;  ///< the modes (1 for a real mode)
  /// Im lambda of the oscillatory modes by ascending frequency
  /// (OscillatoryByFrequency: the blocks' "mode k"; a roll-off's real
  /// filter poles and a mode that turned real are not among them).
  std::vector<double> oscillatory_omega_rad_s;
  double slowest_decay_rate_per_s = 0.0;  ///< min over all eigenvalues of -Re
  /// slowest_decay_rate_per_s > kStabilityFloorPerS.
  bool stable = false;
};

/// Throws std::runtime_error where the closed loop has no eigendecomposition.
/// Every measure here is one of a loop (design/output_feedback.h) at p, from
/// its initial state x0; the 4-DOF forms are those of
/// plant.StateFeedbackLoop() at p = g from f.initial_deviation.
ClosedLoopReport AnalyzeClosedLoop(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p);
ClosedLoopReport AnalyzeClosedLoop(const DesignPlant& plant, const Vector8d& gains);

/// max |u(t)| [Nm] of the linear closed loop from f.initial_deviation on
/// a uniform grid 10 times finer than f.samples over [0, f.horizon_s]; not
/// finite if the closed loop is unstable enough to overflow.
double FinePeakTorque(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p, const Eigen::VectorXd& x0,
                      const FormulationOptions& f);
double FinePeakTorque(const DesignPlant& plant, const Vector8d& gains, const FormulationOptions& f);

/// max |u(t)| [Nm] on the formulation's own grid: the largest local-reduction
/// peak (local_reduction, aggregated) or the largest sample (sampled).
double ConstraintGridPeakTorque(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p, const Eigen::VectorXd& x0,
                                const FormulationOptions& f);
double ConstraintGridPeakTorque(const DesignPlant& plant, const Vector8d& gains, const FormulationOptions& f);

/// What the re-check knows of one member at one gain vector.
struct MemberMeasures {
  ClosedLoopReport closed_loop;
  double fine_peak_torque_Nm = 0.0;  ///< FinePeakTorque from the member's own state
};

/// The closed loop, then the fine-grid peak from `f.initial_deviation`.
/// Throws where the closed loop has no eigendecomposition.
MemberMeasures MeasureMember(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p, const Eigen::VectorXd& x0,
                             const FormulationOptions& f);
MemberMeasures MeasureMember(const DesignPlant& plant, const Vector8d& gains, const FormulationOptions& f);

// The decay bound sigma and its measures, shared by the blocks and
// objectives that bound the slowest decay (decay and smoothed_decay;
// max_decay and max_smoothed_decay).

/// sigma of a member: a constraint member's own; w s when `slack` is the
/// epigraph variable; else min_decay_rate_per_s.
double DecayBound(const FormulationMember& member, const FormulationOptions& options, const double* slack);
/// The re-check of the decay bound: sigma - slowest decay [1/s].
double DecayViolation(const MemberMeasures& m, const FormulationOptions& options, const FormulationMember& member);
/// The robust check of the decay bound: (sigma_min - slowest decay) / max(sigma_min, 1e-3).
double DecayRelativeShortfall(const MemberMeasures& m, const FormulationOptions& options);
/// min over the members in the objective (weight > 0) of slowest decay / w;
/// the member that sets it in *worst_member (left alone when none does).
double WorstWeightedDecay(const std::vector<FormulationMember>& members, const std::vector<MemberMeasures>& measures,
                          int* worst_member);
/// How far a member's weighted decay falls short of the design's worst case J.
double DecayObjectiveShortfall(double J, const MemberMeasures& m, double weight);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_MEMBER_MEASURES_H_
