#ifndef ANTENNA_SIM_DOP853_H_
#define ANTENNA_SIM_DOP853_H_

// The explicit Runge-Kutta method DOP853 of Dormand and Prince (Hairer,
// Norsett and Wanner, "Solving Ordinary Differential Equations I", 2nd ed.,
// section II.10): order 8 with the 5th- and 3rd-order error estimators and the
// 7th-order continuous extension (three more stages, computed only for a step
// that contains an output time). Step-size control and error norm as in
// Hairer's dop853.f:
//
//   err = |h| * E5 / sqrt(n (E5^2 + 0.01 E3^2)),  E_k = || e_k / sc ||_2,
//   sc_i = atol + rtol * max(|y_i|, |y_new,i|),
//   accepted if err <= 1; h_new = h * clamp(0.9 err^(-1/8), 0.2, 10)
//   (no growth right after a rejection).
//
// Odeint and SUNDIALS 6.4 have no 8th-order method with a dense output of the
// method's order; design/performance.md has the measurements that led here.
// The tableau is the published one (the coefficients of dop853.f).

#include <functional>
#include <vector>

#include "sim/integrator.h"

namespace antenna {

/// Thrown when more than max_steps steps lie between two output times, or
/// the step size underflows.
struct Dop853NoProgress {
  double t;
  bool step_underflow;
};

/// Integrates x from *begin to *(end - 1) (no discontinuity of the system
/// inside), calling observer(x, t) at every output time (the first one
/// included); the last output time is stepped onto exactly. Returns the
/// number of accepted steps; `rhs_evaluations` (if not null) is increased by
/// the evaluations made.
/// S is State or DynamicState (instantiated in dop853.cc).
template <class S>
long IntegrateSegmentDop853(const BasicOdeSystem<S>& system, S& x,
                            std::vector<double>::const_iterator begin,
                            std::vector<double>::const_iterator end, double initial_step,
                            double relative_tolerance, double absolute_tolerance, int max_steps,
                            const std::function<void(const S&, double)>& observer);

}  // namespace antenna

#endif  // ANTENNA_SIM_DOP853_H_
