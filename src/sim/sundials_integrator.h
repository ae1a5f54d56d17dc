#ifndef ANTENNA_SIM_SUNDIALS_INTEGRATOR_H_
#define ANTENNA_SIM_SUNDIALS_INTEGRATOR_H_

// One breakpoint-free segment integrated by SUNDIALS CVODE's Adams-Moulton
// method (orders 1-12, fixed-point iteration), with CVODE's own dense output
// onto the output times. Used by sim/integrator.cc only; the only file that
// sees SUNDIALS headers.

#include <functional>
#include <vector>

#include "sim/integrator.h"

namespace antenna {

/// Thrown when more than max_steps steps lie between two output times.
struct SundialsTooMuchWork {
  double t;
};

/// Integrates x from *begin to *(end - 1), calling observer(x, t) at each
/// output time (the first included); returns the number of steps. Errors:
/// std::runtime_error (solver failure), SundialsTooMuchWork, or whatever the
/// system threw.
/// S is State or DynamicState (instantiated in sundials_integrator.cc).
template <class S>
long IntegrateSegmentCvodeAdams(const BasicOdeSystem<S>& system, S& x,
                               std::vector<double>::const_iterator begin,
                               std::vector<double>::const_iterator end, double initial_step,
                               double relative_tolerance, double absolute_tolerance, int max_steps,
                               const std::function<void(const S&, double)>& observer);

}  // namespace antenna

#endif  // ANTENNA_SIM_SUNDIALS_INTEGRATOR_H_
