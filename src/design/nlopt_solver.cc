// NLopt behind NlpSolver (C API: results are codes, not exceptions; the
// nlopt_opt objects are owned by unique_ptrs).
#include <nlopt.h>

#include <exception>
#include <memory>
#include <stdexcept>
#include <type_traits>

#include "design/nlp_solver.h"
#include "design/solver_families.h"

namespace antenna {
namespace {

struct Algorithm {
  const char* name;
  nlopt_algorithm algorithm;
  SolverTraits traits;
};

// Every NLopt algorithm the project uses, and what it can do.
constexpr Algorithm kAlgorithms[] = {
    {"LD_SLSQP", NLOPT_LD_SLSQP, {true, false, true, true}},
    {"LD_MMA", NLOPT_LD_MMA, {true, false, false, true}},
    {"LD_CCSAQ", NLOPT_LD_CCSAQ, {true, false, false, true}},
    {"AUGLAG", NLOPT_LD_AUGLAG, {true, false, true, true}},
    {"LN_COBYLA", NLOPT_LN_COBYLA, {true, true, true, true}},
    {"LN_BOBYQA", NLOPT_LN_BOBYQA, {true, true, false, false}},
};

/// Cap on NLopt's inner dual iterations of MMA/CCSAQ (its default, 100000,
/// spends seconds on one subproblem near a kink of the constraints).
constexpr int kDualMaxEvaluations = 1000;

const char* ResultName(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "SUCCESS";
    case NLOPT_STOPVAL_REACHED: return "STOPVAL_REACHED";
    case NLOPT_FTOL_REACHED: return "FTOL_REACHED";
    case NLOPT_XTOL_REACHED: return "XTOL_REACHED";
    case NLOPT_MAXEVAL_REACHED: return "MAXEVAL_REACHED";
    case NLOPT_MAXTIME_REACHED: return "MAXTIME_REACHED";
    case NLOPT_FAILURE: return "FAILURE";
    case NLOPT_INVALID_ARGS: return "INVALID_ARGS";
    case NLOPT_OUT_OF_MEMORY: return "OUT_OF_MEMORY";
    case NLOPT_ROUNDOFF_LIMITED: return "ROUNDOFF_LIMITED";
    case NLOPT_FORCED_STOP: return "FORCED_STOP";
    default: return "UNKNOWN";
  }
}

struct OptDeleter {
  void operator()(nlopt_opt opt) const { nlopt_destroy(opt); }
};
using Opt = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter>;

struct Context {
  const NlpProblem* problem = nullptr;
  const NlpOptions* options = nullptr;
  nlopt_opt opt = nullptr;
  int evaluations = 0;
  bool stopped_by_control = false;
  std::exception_ptr error;
  RunControl::Clock::time_point started = RunControl::Clock::now();
};

double ObjectiveThunk(unsigned, const double* x, double* grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  ++ctx->evaluations;
  if (const RunControl* control = ctx->options->control) {
    if (control->TimeUp()) {
      ctx->stopped_by_control = true;
      nlopt_force_stop(ctx->opt);
    }
    if (!ctx->options->progress_what.empty()) {
      control->Report(ctx->options->progress_what, ctx->evaluations, ctx->options->max_evaluations, "evaluations",
                      ctx->started);
    }
  }
  try {
    return ctx->problem->objective(x, grad);
  } catch (...) {
    if (!ctx->error) ctx->error = std::current_exception();
    nlopt_force_stop(ctx->opt);
    return 0.0;
  }
}

void ConstraintThunk(unsigned, double* result, unsigned, const double* x, double* grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  try {
    ctx->problem->constraints(x, result, grad);
  } catch (...) {
    if (!ctx->error) ctx->error = std::current_exception();
    nlopt_force_stop(ctx->opt);
  }
}

// The CCSA family's inner dual solve (NLopt parameters, 2.7).
void LimitDual(nlopt_opt opt) { nlopt_set_param(opt, "dual_maxeval", kDualMaxEvaluations); }

class NloptSolver : public NlpSolver {
 public:
  explicit NloptSolver(const Algorithm& a) : name_(a.name), algorithm_(a.algorithm), traits_(a.traits) {}
  const std::string& name() const override { return name_; }
  std::string display_name() const override { return "nlopt " + name_; }
  SolverTraits traits() const override { return traits_; }

  NlpResult Solve(const NlpProblem& problem, const std::vector<double>& x0, const NlpOptions& options) const override {
    const unsigned n = static_cast<unsigned>(problem.variables);
    if (x0.size() != n) throw std::invalid_argument(name_ + ": x0 has the wrong size");
    Opt opt(nlopt_create(algorithm_, n));
    Opt local;
    if (algorithm_ == NLOPT_LD_AUGLAG) {
      local.reset(nlopt_create(NLOPT_LD_MMA, n));
      nlopt_set_xtol_rel(local.get(), options.xtol_rel);
      nlopt_set_ftol_rel(local.get(), options.ftol_rel);
      nlopt_set_maxeval(local.get(), options.max_evaluations);
      LimitDual(local.get());
      nlopt_set_local_optimizer(opt.get(), local.get());
    }
    if (algorithm_ == NLOPT_LD_MMA || algorithm_ == NLOPT_LD_CCSAQ) LimitDual(opt.get());
    Context ctx;
    ctx.problem = &problem;
    ctx.options = &options;
    ctx.opt = opt.get();
    if (!problem.lower.empty()) nlopt_set_lower_bounds(opt.get(), problem.lower.data());
    if (!problem.upper.empty()) nlopt_set_upper_bounds(opt.get(), problem.upper.data());
    if (problem.maximize) {
      nlopt_set_max_objective(opt.get(), ObjectiveThunk, &ctx);
    } else {
      nlopt_set_min_objective(opt.get(), ObjectiveThunk, &ctx);
    }
    if (problem.inequalities > 0) {
      const std::vector<double> tol(static_cast<size_t>(problem.inequalities), options.constraint_tolerance);
      nlopt_add_inequality_mconstraint(opt.get(), static_cast<unsigned>(problem.inequalities), ConstraintThunk, &ctx,
                                       tol.data());
    }
    if (options.xtol_rel > 0.0) nlopt_set_xtol_rel(opt.get(), options.xtol_rel);
    if (options.ftol_rel > 0.0) nlopt_set_ftol_rel(opt.get(), options.ftol_rel);
    nlopt_set_maxeval(opt.get(), options.max_evaluations);
    if (options.max_time_s > 0.0) nlopt_set_maxtime(opt.get(), options.max_time_s);
    if (options.stop_value) nlopt_set_stopval(opt.get(), *options.stop_value);
    if (!options.initial_step.empty()) nlopt_set_initial_step(opt.get(), options.initial_step.data());

    NlpResult r;
    r.x = x0;
    double f = 0.0;
    const nlopt_result code = nlopt_optimize(opt.get(), r.x.data(), &f);
    if (ctx.error) std::rethrow_exception(ctx.error);
    r.termination = ResultName(code);
    r.roundoff_limited = code == NLOPT_ROUNDOFF_LIMITED;
    r.ending = code == NLOPT_MAXEVAL_REACHED || code == NLOPT_MAXTIME_REACHED ||
                       (code == NLOPT_FORCED_STOP && ctx.stopped_by_control)
                   ? SolverEnding::kBudgetExhausted
               : code > 0 ? SolverEnding::kConverged
                          : SolverEnding::kFailed;
    r.objective = f;
    r.evaluations = ctx.evaluations;
    r.iterations = ctx.evaluations;
    return r;
  }

 private:
  std::string name_;
  nlopt_algorithm algorithm_;
  SolverTraits traits_;
};

}  // namespace

std::unique_ptr<NlpSolver> MakeNloptSolver(const std::string& name) {
  for (const Algorithm& a : kAlgorithms)
    if (name == a.name) return std::make_unique<NloptSolver>(a);
  return nullptr;
}

}  // namespace antenna
