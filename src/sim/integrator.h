#ifndef ANTENNA_SIM_INTEGRATOR_H_
#define ANTENNA_SIM_INTEGRATOR_H_

// Integration of x' = f(x, t) for a state of any size: the 4-DOF model's 8
// states (a fixed-size std::array, the fast path) or any other system's
// (DynamicState: the FE mast's slew). DOP853 with its dense output
// (sim/dop853.h, the default), Boost.Odeint's steppers, or SUNDIALS CVODE
// Adams (sim/sundials_integrator.h), restarting at every breakpoint so that
// no step crosses a discontinuity of f; the same options, terminations and
// time limit for every size.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/option_schema.h"
#include "core/run_control.h"

namespace antenna {

/// The state (th1..th4, th1'..th4') [rad, rad/s].
using State = std::array<double, 8>;
/// A state of any size.
using DynamicState = std::vector<double>;

enum class IntegratorMethod {
  kDopri5,          ///< runge_kutta_dopri5 with dense output (order 5(4))
  kFehlberg78,      ///< runge_kutta_fehlberg78, controlled (order 7(8))
  kBulirschStoer,   ///< bulirsch_stoer, controlled: steps onto every output time
  kBulirschStoerDense,  ///< bulirsch_stoer_dense_out: interpolates the output times
  kDop853,              ///< Dormand-Prince 8(5,3) with its 7th-order dense output (sim/dop853.h)
  kCvodeAdams,          ///< SUNDIALS CVODE, Adams-Moulton (orders 1-12), fixed-point iteration
};

/// The problem files' names: dop853 (the default), bulirsch_stoer_dense,
/// cvode_adams, bulirsch_stoer, dopri5, fehlberg78.
inline constexpr EnumNames<IntegratorMethod, 6> kIntegratorMethodNames{{{
    {IntegratorMethod::kDop853, "dop853"},
    {IntegratorMethod::kBulirschStoerDense, "bulirsch_stoer_dense"},
    {IntegratorMethod::kCvodeAdams, "cvode_adams"},
    {IntegratorMethod::kBulirschStoer, "bulirsch_stoer"},
    {IntegratorMethod::kDopri5, "dopri5"},
    {IntegratorMethod::kFehlberg78, "fehlberg78"},
}}};
inline const char* ToString(IntegratorMethod method) { return kIntegratorMethodNames.Name(method); }

/// Defaults: DOP853 (the series right-hand side, sim/dop853.h) at rtol 1e-11,
/// atol 1e-13; the maneuver of the speed target ends within 1.3e-10 of the
/// former default, Odeint's dense Bulirsch-Stoer (tests/fast_simulator_test.cc,
/// design/performance.md). fehlberg78 is offered, but odeint's error estimate
/// for it does not control the error on this problem (design/simulator.md);
/// CVODE's Adams method is offered for comparison: the fewest right-hand
/// sides, but several times DOP853's cost per step on this 8-state system.
struct IntegratorOptions {
  IntegratorMethod method = IntegratorMethod::kDop853;
  /// Odeint's error control: |err_i| <= atol + rtol (|x_i| + dt |x'_i|).
  double relative_tolerance = 1e-11;
  double absolute_tolerance = 1e-13;
  /// Steps allowed between two consecutive output times (odeint's
  /// max_step_checker); more is reported as kMaxSteps, not as success.
  int max_steps = 100000;
  double initial_step_s = 1e-3;
  /// Set by the job runner, not by a problem file: the time limit and the
  /// progress line. Null: no limit, no progress.
  const RunControl* control = nullptr;

  static constexpr int kMaxMaxSteps = 10000000;  ///< bound on max_steps
  /// Errors name the problem-file key first ("rtol: must be in [1e-15, 1)"):
  /// IntegratorOptionSchema's bounds.
  bool IsValid(std::string* error) const;
};
/// The scalar keys of `integrator:` (core/option_schema.h).
const OptionSchema<IntegratorOptions>& IntegratorOptionSchema();

struct IntegrationStats {
  long steps = 0;
  long rhs_evaluations = 0;
};

/// How an integration ended. kDiverged: an output state was not finite or
/// beyond kDivergenceBound (the run keeps the outputs before it).
enum class IntegrationTermination { kCompleted, kMaxSteps, kDiverged, kFailed, kTimeLimit };
inline constexpr EnumNames<IntegrationTermination, 5> kIntegrationTerminationNames{{{
    {IntegrationTermination::kCompleted, "completed"},
    {IntegrationTermination::kMaxSteps, "max_steps"},
    {IntegrationTermination::kDiverged, "diverged"},
    {IntegrationTermination::kFailed, "failed"},
    {IntegrationTermination::kTimeLimit, "time_limit"},
}}};
inline const char* ToString(IntegrationTermination t) { return kIntegrationTerminationNames.Name(t); }

/// |x_i| above this [rad, rad/s] is divergence: 10^6 rad is 160,000 turns,
/// no motion of this structure.
inline constexpr double kDivergenceBound = 1e6;

template <class S>
struct BasicIntegrationResult {
  std::vector<double> t;
  std::vector<S> x;
  IntegrationStats stats;
  IntegrationTermination termination = IntegrationTermination::kCompleted;
  std::string message;  ///< why it stopped, if not completed
  bool completed() const { return termination == IntegrationTermination::kCompleted; }
};
using IntegrationResult = BasicIntegrationResult<State>;
using DynamicIntegrationResult = BasicIntegrationResult<DynamicState>;

template <class S>
using BasicOdeSystem = std::function<void(const S& x, S& dxdt, double t)>;
using OdeSystem = BasicOdeSystem<State>;
using DynamicOdeSystem = BasicOdeSystem<DynamicState>;

/// The output grid: `points` uniform times on [t0, t_end] plus every
/// breakpoint inside, sorted and without duplicates.
std::vector<double> OutputTimes(double t0, double t_end, int points,
                                const std::vector<double>& breakpoints);

/// Integrates from output_times.front() to output_times.back(), restarting
/// the stepper at each breakpoint; output_times must contain every
/// breakpoint that lies inside (OutputTimes does that).
IntegrationResult Integrate(const OdeSystem& system, const State& x0,
                            const std::vector<double>& output_times,
                            const std::vector<double>& breakpoints,
                            const IntegratorOptions& options);
/// The same for a state of any size (x0's; at least 1).
DynamicIntegrationResult Integrate(const DynamicOdeSystem& system, const DynamicState& x0,
                                   const std::vector<double>& output_times,
                                   const std::vector<double>& breakpoints,
                                   const IntegratorOptions& options);

}  // namespace antenna

#endif  // ANTENNA_SIM_INTEGRATOR_H_
