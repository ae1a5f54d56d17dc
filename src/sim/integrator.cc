#include "sim/integrator.h"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdio>

#include "sim/dop853.h"
#include "sim/sundials_integrator.h"

namespace antenna {

namespace odeint = boost::numeric::odeint;

const OptionSchema<IntegratorOptions>& IntegratorOptionSchema() {
  using O = IntegratorOptions;
  static const OptionSchema<O> schema = {
      NumberOption("rtol", &O::relative_tolerance, ClosedOpen(1e-15, 1.0), "",
                   "relative error per step (the error of x_i within atol + rtol times its size)"),
      NumberOption("atol", &O::absolute_tolerance, ClosedOpen(1e-300, 1.0), "", "absolute error per step"),
      IntegerOption("max_steps", &O::max_steps, 1, O::kMaxMaxSteps,
                    "steps allowed between two output times (more ends max_steps)"),
      NumberOption("initial_step_s", &O::initial_step_s, OpenClosed(0.0, 1e3), "s", "the first step"),
  };
  return schema;
}

bool IntegratorOptions::IsValid(std::string* error) const {
  return CheckOptions(IntegratorOptionSchema(), *this, error);
}

std::vector<double> OutputTimes(double t0, double t_end, int points,
                                const std::vector<double>& breakpoints) {
  std::vector<double> t;
  const int n = std::max(points, 2);
  for (int i = 0; i < n; ++i) t.push_back(t0 + (t_end - t0) * i / (n - 1));
  t.back() = t_end;
  for (double b : breakpoints)
    if (b > t0 && b < t_end) t.push_back(b);
  std::sort(t.begin(), t.end());
  // Merge times closer than rounding; keep breakpoints exact.
  std::vector<double> out;
  for (double x : t) {
    if (!out.empty() && std::abs(x - out.back()) <= 1e-12 * std::max(1.0, std::abs(x))) {
      if (std::find(breakpoints.begin(), breakpoints.end(), x) != breakpoints.end()) out.back() = x;
      continue;
    }
    out.push_back(x);
  }
  return out;
}

namespace {

struct Diverged {
  double t;
};

// Records the outputs; the first time of a segment after the first is the
// previous segment's last and is skipped.
template <class S>
struct Recorder {
  BasicIntegrationResult<S>* out;
  bool skip_first;
  bool first = true;
  void operator()(const S& state, double t) {
    for (double v : state) {
      if (!(std::abs(v) <= kDivergenceBound)) throw Diverged{t};
    }
    if (first && skip_first) {
      first = false;
      return;
    }
    first = false;
    out->t.push_back(t);
    out->x.push_back(state);
  }
};

template <class Stepper, class S>
size_t IntegrateSegment(Stepper stepper, const BasicOdeSystem<S>& counted, S& x,
                        std::vector<double>::const_iterator begin,
                        std::vector<double>::const_iterator end, double dt, int max_steps,
                        BasicIntegrationResult<S>* out, bool skip_first) {
  Recorder<S> observer{out, skip_first};
  return odeint::integrate_times(stepper, counted, x, begin, end, dt, std::ref(observer),
                                 odeint::max_step_checker(max_steps));
}

template <class S>
BasicIntegrationResult<S> IntegrateAnySize(const BasicOdeSystem<S>& system, const S& x0,
                                           const std::vector<double>& times, const std::vector<double>& breakpoints,
                                           const IntegratorOptions& options) {
  BasicIntegrationResult<S> out;
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  if (times.size() < 2) throw std::invalid_argument("Integrate: need at least two output times");
  long rhs = 0;
  const RunControl* control = options.control;
  const double t_first = times.front(), span_all = times.back() - times.front();
  const RunControl::Clock::time_point started = RunControl::Clock::now();
  const BasicOdeSystem<S> counted = [&](const S& x, S& dxdt, double t) {
    if (control && (++rhs & 1023) == 0) {
      if (control->TimeUp()) throw TimeLimitReached{};
      control->Report("integrating", t - t_first, span_all, "s", started);
    } else if (!control) {
      ++rhs;
    }
    system(x, dxdt, t);
  };
  // Segment ends: the breakpoints strictly inside, and the last time.
  std::vector<double> ends;
  for (double b : breakpoints)
    if (b > times.front() && b < times.back()) ends.push_back(b);
  std::sort(ends.begin(), ends.end());
  ends.push_back(times.back());

  S x = x0;
  auto seg_begin = times.begin();
  const double atol = options.absolute_tolerance, rtol = options.relative_tolerance;
  try {
    for (size_t s = 0; s < ends.size(); ++s) {
      auto seg_end = std::find(seg_begin, times.end(), ends[s]);
      if (seg_end == times.end()) throw std::invalid_argument("Integrate: a breakpoint is not an output time");
      ++seg_end;  // inclusive
      const double span = *(seg_end - 1) - *seg_begin;
      const double dt = std::min(options.initial_step_s, span > 0 ? span : options.initial_step_s);
      const bool skip_first = s > 0;
      size_t steps = 0;
      switch (options.method) {
        case IntegratorMethod::kDopri5:
          steps = IntegrateSegment(
              odeint::make_dense_output(atol, rtol, odeint::runge_kutta_dopri5<S>()), counted,
              x, seg_begin, seg_end, dt, options.max_steps, &out, skip_first);
          break;
        case IntegratorMethod::kFehlberg78:
          steps = IntegrateSegment(
              odeint::make_controlled(atol, rtol, odeint::runge_kutta_fehlberg78<S>()),
              counted, x, seg_begin, seg_end, dt, options.max_steps, &out, skip_first);
          break;
        case IntegratorMethod::kBulirschStoer:
          // Few output times: cheaper than the dense variant, which spends a
          // third of its instructions in boost::math factorials (callgrind,
          // design/performance.md).
          steps = IntegrateSegment(odeint::bulirsch_stoer<S>(atol, rtol), counted, x,
                                   seg_begin, seg_end, dt, options.max_steps, &out, skip_first);
          break;
        case IntegratorMethod::kBulirschStoerDense:
          steps = IntegrateSegment(odeint::bulirsch_stoer_dense_out<S>(atol, rtol), counted, x,
                                   seg_begin, seg_end, dt, options.max_steps, &out, skip_first);
          break;
        case IntegratorMethod::kDop853: {
          Recorder<S> observer{&out, skip_first};
          steps = static_cast<size_t>(IntegrateSegmentDop853<S>(
              counted, x, seg_begin, seg_end, dt, rtol, atol, options.max_steps, std::ref(observer)));
          break;
        }
        case IntegratorMethod::kCvodeAdams: {
          Recorder<S> observer{&out, skip_first};
          steps = static_cast<size_t>(IntegrateSegmentCvodeAdams<S>(
              counted, x, seg_begin, seg_end, dt, rtol, atol, options.max_steps, std::ref(observer)));
          break;
        }
      }
      out.stats.steps += static_cast<long>(steps);
      if (out.x.empty()) {
        throw std::runtime_error("the integrator produced no output (segment " + std::to_string(s) +
                                 " of " + std::to_string(ends.size()) + ", " +
                                 std::to_string(seg_end - seg_begin) + " times)");
      }
      // Restart the next segment from the breakpoint's state exactly.
      x = out.x.back();
      seg_begin = seg_end - 1;
    }
  } catch (const Diverged& d) {
    out.termination = IntegrationTermination::kDiverged;
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "the state left the finite range (|x_i| > %g or not finite) at t = %.6g s",
                  kDivergenceBound, d.t);
    out.message = buf;
  } catch (const TimeLimitReached&) {
    out.termination = IntegrationTermination::kTimeLimit;
    out.message = "the time limit was reached";
  } catch (const Dop853NoProgress& e) {
    out.termination = IntegrationTermination::kMaxSteps;
    out.message = (e.step_underflow ? "the step size underflowed at t = " : "more than max_steps steps between two output times at t = ") +
                  std::to_string(e.t) + " s";
  } catch (const SundialsTooMuchWork& e) {
    out.termination = IntegrationTermination::kMaxSteps;
    out.message = "more than max_steps steps between two output times (at t = " + std::to_string(e.t) + " s)";
  } catch (const odeint::no_progress_error& e) {
    out.termination = IntegrationTermination::kMaxSteps;
    out.message = std::string("more than max_steps steps between two output times: ") + e.what();
  } catch (const std::runtime_error& e) {
    out.termination = IntegrationTermination::kFailed;
    out.message = e.what();
  }
  out.stats.rhs_evaluations = rhs;
  return out;
}

}  // namespace

IntegrationResult Integrate(const OdeSystem& system, const State& x0, const std::vector<double>& times,
                            const std::vector<double>& breakpoints, const IntegratorOptions& options) {
  return IntegrateAnySize<State>(system, x0, times, breakpoints, options);
}

DynamicIntegrationResult Integrate(const DynamicOdeSystem& system, const DynamicState& x0,
                                   const std::vector<double>& times, const std::vector<double>& breakpoints,
                                   const IntegratorOptions& options) {
  if (x0.empty()) throw std::invalid_argument("Integrate: the state is empty");
  return IntegrateAnySize<DynamicState>(system, x0, times, breakpoints, options);
}

}  // namespace antenna
