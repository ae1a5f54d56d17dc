#include "sim/sundials_integrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

namespace antenna {
namespace {

// The ODE and the first exception its evaluation threw: SUNDIALS is C, so
// no exception may cross it; the callback reports a failure and the
// exception is rethrown after the solver returned.
template <class S>
struct Callback {
  const BasicOdeSystem<S>* system;
  std::exception_ptr error;
  S x, dx;  // of the state's size
};

template <class S>
int Rhs(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* cb = static_cast<Callback<S>*>(user_data);
  try {
    const double* yv = N_VGetArrayPointer(y);
    double* dv = N_VGetArrayPointer(ydot);
    const size_t n = cb->x.size();
    for (size_t i = 0; i < n; ++i) cb->x[i] = yv[i];
    (*cb->system)(cb->x, cb->dx, t);
    for (size_t i = 0; i < n; ++i) dv[i] = cb->dx[i];
    return 0;
  } catch (...) {
    cb->error = std::current_exception();
    return -1;  // unrecoverable
  }
}

// RAII for the context, the vector and the solver memory.
struct Sundials {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  void* memory = nullptr;
  SUNNonlinearSolver nonlinear = nullptr;
  explicit Sundials(sunindextype n) {
    if (SUNContext_Create(nullptr, &context) != 0) throw std::runtime_error("SUNContext_Create failed");
    y = N_VNew_Serial(n, context);
  }
  ~Sundials() {
    if (memory) {
      CVodeFree(&memory);
    }
    if (nonlinear) SUNNonlinSolFree(nonlinear);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
  Sundials(const Sundials&) = delete;
  Sundials& operator=(const Sundials&) = delete;
};

void Check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string(what) + " failed (SUNDIALS flag " + std::to_string(flag) + ")");
}

}  // namespace

template <class S>
long IntegrateSegmentCvodeAdams(const BasicOdeSystem<S>& system, S& x,
                               std::vector<double>::const_iterator begin,
                               std::vector<double>::const_iterator end, double dt,
                               double relative_tolerance, double absolute_tolerance, int max_steps,
                               const std::function<void(const S&, double)>& observer) {
  const size_t n = x.size();
  Sundials s(static_cast<sunindextype>(n));
  Callback<S> cb{&system, nullptr, x, x};
  double* yv = N_VGetArrayPointer(s.y);
  for (size_t i = 0; i < n; ++i) yv[i] = x[i];
  const double t0 = *begin, t_end = *(end - 1);
  s.memory = CVodeCreate(CV_ADAMS, s.context);
  if (!s.memory) throw std::runtime_error("CVodeCreate failed");
  Check(CVodeInit(s.memory, Rhs<S>, t0, s.y), "CVodeInit");
  Check(CVodeSStolerances(s.memory, relative_tolerance, absolute_tolerance), "CVodeSStolerances");
  Check(CVodeSetUserData(s.memory, &cb), "CVodeSetUserData");
  s.nonlinear = SUNNonlinSol_FixedPoint(s.y, 0, s.context);
  Check(CVodeSetNonlinearSolver(s.memory, s.nonlinear), "CVodeSetNonlinearSolver");
  Check(CVodeSetMaxNumSteps(s.memory, max_steps), "CVodeSetMaxNumSteps");
  Check(CVodeSetInitStep(s.memory, dt), "CVodeSetInitStep");
  Check(CVodeSetStopTime(s.memory, t_end), "CVodeSetStopTime");
  observer(x, t0);
  for (auto it = begin + 1; it != end; ++it) {
    double t_reached = t0;
    const int flag = CVode(s.memory, *it, s.y, &t_reached, CV_NORMAL);
    if (cb.error) std::rethrow_exception(cb.error);
    if (flag == CV_TOO_MUCH_WORK) throw SundialsTooMuchWork{t_reached};
    Check(flag, "CVode");
    for (size_t i = 0; i < n; ++i) x[i] = yv[i];
    observer(x, *it);
  }
  long steps = 0;
  CVodeGetNumSteps(s.memory, &steps);
  return steps;
}

template long IntegrateSegmentCvodeAdams<State>(const OdeSystem&, State&, std::vector<double>::const_iterator,
                                                std::vector<double>::const_iterator, double, double, double, int,
                                                const std::function<void(const State&, double)>&);
template long IntegrateSegmentCvodeAdams<DynamicState>(const DynamicOdeSystem&, DynamicState&,
                                                       std::vector<double>::const_iterator,
                                                       std::vector<double>::const_iterator, double, double,
                                                       double, int,
                                                       const std::function<void(const DynamicState&, double)>&);

}  // namespace antenna
