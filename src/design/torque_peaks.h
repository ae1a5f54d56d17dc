#ifndef ANTENNA_DESIGN_TORQUE_PEAKS_H_
#define ANTENNA_DESIGN_TORQUE_PEAKS_H_

// The torque limit |u(t)| <= u_max for all t in [0, T] as a semi-infinite
// constraint, by local reduction: the constraint rows are the local maxima
// of |u(t)| of the linear closed loop
//
//   z(t) = exp(A_cl t) z0,   u(t) = -N g . z(t),   N = m L^3,
//
// found on a coarse grid and refined to the exact peak time by a
// safeguarded Newton iteration on u'(t) = -N g^T A_cl z(t) = 0 (with
// u''(t) = -N g^T A_cl^2 z(t)). At an interior peak t*(g) the envelope
// theorem gives d u(t*(g), g)/dg = du/dg at fixed t*, because u'(t*) = 0:
//
//   du(t)/dg_l = -N z_l(t) - N g^T dz(t)/dg_l,  dz(t)/dg_l = [dexp(A_cl t)/dg_l] z0,
//
// which with W = dz/dg (8 x 8) solves W' = A_cl W - N d z^T, W(0) = 0:
// W(t) is the upper-right block of exp([[A_cl, -N d z0^T], [0, A_cl^T]] t)
// (Van Loan); d = A^-1 [0; b]. Only the row g^T W is needed: one 16 x 16
// exponential exp(M h) per call propagates it over the grid, and a Taylor
// series on the vector carries it from the grid point below each peak to
// the peak (redone in 2, 4, ... pieces where it would not converge). A peak at
// t = 0 or t = T (an end of the interval) is a row too, with the same
// formula at its fixed t.
// The maximum over the rows equals max |u| over [0, T] wherever the coarse
// grid separates the local maxima (design/gain-design.md, "Torque limit").

#include <vector>

#include <Eigen/Core>

#include "design/closed_loop.h"
#include "design/output_feedback.h"

namespace antenna {

struct TorquePeakOptions {
  /// Coarse grid on [0, T] that finds the candidates (0.05 s apart for the
  /// default T = 120 s: 8 per period at 15 rad/s).
  int coarse_samples = 2401;
  /// Keep at most this many peaks, the largest |u| first.
  int max_peaks = 40;
  /// Newton steps per peak (each with bisection as a safeguard).
  int max_newton_iterations = 30;
  /// Peak times are refined to this [s].
  double time_tolerance_s = 1e-12;
  bool with_gradient = true;

  bool IsValid(std::string* error) const;
};

struct TorquePeak {
  double t_s = 0.0;
  double torque_Nm = 0.0;           ///< u(t*), signed
  bool at_end = false;              ///< t* is 0 or T (not a stationary point)
  ParameterRow gradient;            ///< du(t*)/dp (the state feedback: du/dg)
};

/// The local maxima of |u(t)| = |s p^T M x(t)| of an output-feedback loop
/// (design/output_feedback.h) on [0, horizon_s] from x(0) = x0, largest
/// first. The header's formulas with N g^T z -> s p^T M x, d = E^-1 b and
/// Q = -s d x0^T: du/dp = -s (M x)^T + (c W) M^T. Throws std::invalid_argument
/// for invalid options, loop or sizes.
std::vector<TorquePeak> LoopTorquePeaks(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p,
                                        const Eigen::VectorXd& x0, double horizon_s,
                                        const TorquePeakOptions& options = {});

/// The state feedback of the 4-DOF plant: LoopTorquePeaks of
/// plant.StateFeedbackLoop() at p = g. `gains` in report units, `z0` the
/// initial state (th3 - alpha).
std::vector<TorquePeak> ClosedLoopTorquePeaks(const DesignPlant& plant, const Vector8d& gains,
                                              const Vector8d& z0, double horizon_s,
                                              const TorquePeakOptions& options = {});

}  // namespace antenna

#endif  // ANTENNA_DESIGN_TORQUE_PEAKS_H_
