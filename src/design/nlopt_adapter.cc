// NLopt adapter for GainFormulation (C API: results are codes, not exceptions).
#include "design/nlopt_adapter.h"

#include <nlopt.h>

#include <stdexcept>

namespace antenna {
namespace {

struct Context {
  const GainFormulation* f = nullptr;
  FormulationWorkspace workspace;
  int iterations = 0;
  const SolverOptions* options = nullptr;
  nlopt_opt opt = nullptr;
  RunControl::Clock::time_point started = RunControl::Clock::now();
};

double ObjectiveThunk(unsigned, const double* x, double* grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  ++ctx->iterations;
  if (const RunControl* control = ctx->options->control) {
    if (control->TimeUp()) nlopt_force_stop(ctx->opt);
    control->Report("optimizing (" + ctx->options->algorithm + ")", ctx->iterations, ctx->options->max_evaluations,
                    "evaluations", ctx->started);
  }
  return ctx->f->Objective(x, grad);
}

void ConstraintThunk(unsigned, double* result, unsigned, const double* x, double* grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  ctx->f->Constraints(x, result, grad, &ctx->workspace);
}

nlopt_algorithm Algorithm(const std::string& name) {
  if (name == "LD_SLSQP") return NLOPT_LD_SLSQP;
  if (name == "LD_MMA") return NLOPT_LD_MMA;
  if (name == "LD_CCSAQ") return NLOPT_LD_CCSAQ;
  if (name == "LN_COBYLA") return NLOPT_LN_COBYLA;
  if (name == "AUGLAG") return NLOPT_LD_AUGLAG;
  throw std::invalid_argument("unknown NLopt algorithm '" + name +
                              "' (LD_SLSQP, LD_MMA, LD_CCSAQ, LN_COBYLA, AUGLAG)");
}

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

// The CCSA family's inner dual solve (NLopt parameters, 2.7).
void LimitDual(nlopt_opt opt) { nlopt_set_param(opt, "dual_maxeval", kDualMaxEvaluations); }

}  // namespace

bool IsKnownNloptAlgorithm(const std::string& name) {
  try {
    Algorithm(name);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

OptimizationResult SolveWithNlopt(const GainFormulation& f, const std::vector<double>& x0,
                                  const SolverOptions& options) {
  const nlopt_algorithm algorithm = Algorithm(options.algorithm);
  const unsigned n = f.num_variables(), m = f.num_constraints();
  if (x0.size() != n) throw std::invalid_argument("SolveWithNlopt: x0 has the wrong size");
  nlopt_opt opt = nlopt_create(algorithm, n);
  nlopt_opt local = nullptr;
  if (algorithm == NLOPT_LD_AUGLAG) {
    local = nlopt_create(NLOPT_LD_MMA, n);
    nlopt_set_xtol_rel(local, options.relative_tolerance);
    nlopt_set_ftol_rel(local, options.relative_tolerance);
    nlopt_set_maxeval(local, options.max_evaluations);
    LimitDual(local);
    nlopt_set_local_optimizer(opt, local);
  }
  if (algorithm == NLOPT_LD_MMA || algorithm == NLOPT_LD_CCSAQ) LimitDual(opt);
  Context ctx;
  ctx.f = &f;
  ctx.options = &options;
  ctx.opt = opt;
  const std::vector<double> lb = f.LowerBounds(), ub = f.UpperBounds();
  nlopt_set_lower_bounds(opt, lb.data());
  nlopt_set_upper_bounds(opt, ub.data());
  nlopt_set_min_objective(opt, ObjectiveThunk, &ctx);
  const std::vector<double> tol(m, 1e-9);
  nlopt_add_inequality_mconstraint(opt, m, ConstraintThunk, &ctx, tol.data());
  nlopt_set_xtol_rel(opt, options.relative_tolerance);
  nlopt_set_ftol_rel(opt, options.relative_tolerance);
  nlopt_set_maxeval(opt, options.max_evaluations);
  nlopt_set_maxtime(opt, options.max_time_s);
  // Derivative-free methods: start with steps of 10 % of the scaled variables.
  const std::vector<double> step(n, 0.1);
  nlopt_set_initial_step(opt, step.data());

  OptimizationResult r;
  r.solver = "nlopt " + options.algorithm;
  r.x = x0;
  double fmin = 0.0;
  const nlopt_result code = nlopt_optimize(opt, r.x.data(), &fmin);
  r.termination = ResultName(code);
  r.ending = code == NLOPT_MAXEVAL_REACHED || code == NLOPT_MAXTIME_REACHED ? SolverEnding::kBudgetExhausted
             : code > 0                                                     ? SolverEnding::kConverged
                                                                            : SolverEnding::kFailed;
  r.objective = fmin;
  r.iterations = ctx.iterations;
  r.evaluations = ctx.workspace.evaluations;
  if (local) nlopt_destroy(local);
  nlopt_destroy(opt);
  return r;
}

}  // namespace antenna
