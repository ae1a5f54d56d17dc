#ifndef ANTENNA_MODEL_MAST_IDENTIFICATION_H_
#define ANTENNA_MODEL_MAST_IDENTIFICATION_H_

// Identification of the double-pendulum mast (section 2.3, eqs. 2.36-2.42):
// find lambda1, lambda2 and R so that the model's two natural frequencies and
// the crossover point of its second mode equal the cantilever's.
//
// Posed as a Ceres least-squares problem with three residuals
//   r1 = omega1(p)/omega1* - 1,  r2 = omega2(p)/omega2* - 1,  r3 = K(p) - K*,
// where omega_i(p) solve det(K - omega^2 M) = 0 for the mast's M (from its
// kinetic energies (2.15), (2.17), (2.23), not the printed A, B, C) and K(p)
// is the crossover x/L of the second mode shape (2.39)-(2.40).

#include <functional>
#include <string>

#include "core/run_control.h"
#include <vector>

#include <Eigen/Core>

#include "core/enum_names.h"

namespace antenna {

/// The fixed part of the mast model (everything but lambda1, lambda2, R).
struct MastModelData {
  double length_m = 0.0;                  ///< L
  double mass_per_length_kg_per_m = 0.0;  ///< m
  double tip_mass_kg = 0.0;               ///< M0
  double tip_offset_m = 0.0;              ///< L0
};

/// What the double pendulum must match.
struct MastIdentificationTargets {
  double omega1_rad_s = 0.0;
  double omega2_rad_s = 0.0;
  double crossover_x_over_L = 0.0;  ///< K of the second mode
};

struct MastIdentificationOptions {
  /// Multi-start: every combination of these initial values is a start.
  std::vector<double> initial_length_ratios = {0.25, 0.5, 1.0, 2.0, 3.0, 5.0, 10.0};
  std::vector<double> initial_stiffnesses_Nm_per_rad = {1e5, 3e5, 1e6, 3e6, 1e7};
  /// Ceres Levenberg-Marquardt iterations per start.
  int max_iterations = 200;
  /// A start has found a root if max |r_i| is below this (the residuals are
  /// relative errors; 1e-10 is far below the targets' printed 3-4 digits).
  double root_residual_tolerance = 1e-10;
  /// Two roots are the same if lambda1, lambda2 and R agree to this.
  double distinct_relative_tolerance = 1e-6;
  /// The cantilever's first mode shape as a function of x/L, scaled to 1 at
  /// the tip. Used to choose among several roots; unset: most starts wins.
  std::function<double(double)> reference_mode1_shape;

  static constexpr std::size_t kMaxStarts = 10000;  ///< bound on the start grid
  static constexpr int kMaxIterations = 10000;      ///< bound on max_iterations
  /// Errors name the problem-file key (identify.starts) first.
  /// The time limit (antenna run --time-limit), checked before each start
  /// and inside Ceres; null: none.
  const RunControl* control = nullptr;
  bool IsValid(std::string* error) const;
};

/// One solution of the three identification equations.
struct MastRoot {
  double lambda1_Nm_per_rad = 0.0;
  double lambda2_Nm_per_rad = 0.0;
  double length_ratio = 0.0;       ///< R = L1/L2
  Eigen::Vector3d residuals = Eigen::Vector3d::Zero();
  double residual = 0.0;           ///< max |r_i|
  int starts = 0;                  ///< how many starts converged to it
  /// th1/th2 of the first mode.
  double mode1_angle_ratio = 0.0;
  /// The joint's position x/L = R/(R+1) and its mode-1 deflection relative to
  /// the tip's, L1 th1 / (L1 th1 + L2 th2).
  double joint_x_over_L = 0.0;
  double mode1_joint_deflection = 0.0;
  /// |mode1_joint_deflection - reference shape at the joint| (if given).
  double mode1_shape_mismatch = 0.0;
};

/// How the identification ended.
enum class IdentificationTermination {
  kConverged,      ///< at least one root found
  kNoRoot,         ///< no start reached the residual tolerance
  kTimeLimit,      ///< the time limit stopped the starts (the roots so far are reported)
};
inline constexpr EnumNames<IdentificationTermination, 3> kIdentificationTerminationNames{{{
    {IdentificationTermination::kConverged, "converged"},
    {IdentificationTermination::kNoRoot, "no_root"},
    {IdentificationTermination::kTimeLimit, "time_limit"},
}}};
inline const char* ToString(IdentificationTermination t) { return kIdentificationTerminationNames.Name(t); }

struct MastIdentificationSummary {
  IdentificationTermination termination = IdentificationTermination::kNoRoot;
  std::string message;
  std::vector<MastRoot> roots;  ///< distinct roots, sorted by R
  int selected = -1;            ///< index into roots, -1 if none
  std::string selection_reason;
  int starts = 0;
  int converged_starts = 0;
  int total_iterations = 0;

  /// One paragraph: roots found, the selected one and why.
  std::string BriefReport() const;
};

/// Residuals r(p) of the identification equations for given parameters.
Eigen::Vector3d IdentificationResiduals(const MastModelData& mast,
                                        const MastIdentificationTargets& targets,
                                        double lambda1_Nm_per_rad,
                                        double lambda2_Nm_per_rad,
                                        double length_ratio);

/// Solves the identification from every start and reports each distinct root.
/// Selection: the root whose first mode deflects the joint like the
/// reference (cantilever) first mode does; see options.reference_mode1_shape.
MastIdentificationSummary IdentifyMast(const MastModelData& mast,
                                       const MastIdentificationTargets& targets,
                                       const MastIdentificationOptions& options = {});

}  // namespace antenna

#endif  // ANTENNA_MODEL_MAST_IDENTIFICATION_H_
