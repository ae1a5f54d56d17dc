#ifndef ANTENNA_DESIGN_RECHECK_H_
#define ANTENNA_DESIGN_RECHECK_H_

// The re-check of a designed gain vector: its constraints recomputed from
// scratch on a finer grid, never taken from a solver. The design job calls
// it for every start and for the design.

#include <complex>
#include <vector>

#include "design/closed_loop.h"
#include "design/formulation.h"

namespace antenna {

/// Closed-loop figures of merit of one gain vector.
struct ClosedLoopReport {
  std::vector<std::complex<double>> eigenvalues;  ///< all 8, sorted
  std::vector<double> omega_rad_s;     ///< the 4 modes, ascending
  std::vector<double> damping_ratios;  ///< the 4 modes (1 for a real mode)
  double slowest_decay_rate_per_s = 0.0;  ///< min over all eigenvalues of -Re
  bool stable = false;
};

ClosedLoopReport AnalyzeClosedLoop(const DesignPlant& plant, const Vector8d& gains);

/// max |u(t)| [Nm] of the linear closed loop from f.initial_deviation on
/// a uniform grid 10 times finer than f.samples over [0, f.horizon_s]; not
/// finite if the closed loop is unstable enough to overflow.
double FinePeakTorque(const DesignPlant& plant, const Vector8d& gains, const FormulationOptions& f);

/// The largest of: max(0, peak |u| - u_max) [Nm] on the fine grid
/// (min_norm, max_decay), max(0, beta_min - beta_k), the frequency windows
/// [rad/s] and sigma_min - slowest decay [1/s] (min_norm,
/// min_peak_torque), and the instability -slowest decay [1/s]. 0 when every
/// constraint holds.
double ConstraintViolation(const DesignPlant& plant, const Vector8d& gains, const FormulationOptions& f,
                           const ClosedLoopReport& closed_loop);

/// The re-check of a multi-model design: the objective in natural units of
/// the worst member (max_decay: min over members of decay / w; the peak
/// torque: max of w peak [Nm]; min_norm: 1/2 (g - g_ref)^T W (g - g_ref)) and
/// the largest ConstraintViolation over the members, each from its own
/// initial state. A constraint member (weight 0) is not in the objective;
/// its violation is max(0, its sigma - decay, peak - u_max). Throws std::runtime_error where a member's closed loop has
/// no eigendecomposition.
struct MembersRecheck {
  double objective = 0.0;
  double constraint_violation = 0.0;
  int worst_member = 0;  ///< the member that sets the objective (max_decay, min_peak_torque)
};
MembersRecheck RecheckMembers(const std::vector<FormulationMember>& members, const Vector8d& gains,
                              const FormulationOptions& f);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_RECHECK_H_
