#include "design/solve_gain_problem.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace antenna {
namespace {

// The design solvers: those of the registry that take inequality rows.
bool IsDesignSolver(const std::string& name) {
  for (const std::string& known : NlpSolverNames())
    if (name == known) return MakeNlpSolver(name)->traits().inequality_constraints;
  return false;
}

std::string DesignSolverList() {
  std::string list;
  for (const std::string& name : NlpSolverNames())
    if (IsDesignSolver(name)) list += (list.empty() ? "" : ", ") + name;
  return list;
}

// The formulation as an NlpProblem; `workspace` keeps its last evaluation.
NlpProblem GainProblem(const GainFormulation& f, FormulationWorkspace& workspace) {
  const int n = f.num_variables(), m = f.num_constraints();
  NlpProblem problem;
  problem.variables = n;
  problem.lower = f.LowerBounds();
  problem.upper = f.UpperBounds();
  problem.objective = [&f](const double* x, double* grad) { return f.Objective(x, grad); };
  problem.inequalities = m;
  problem.constraints = [&f, &workspace](const double* x, double* c, double* jac) {
    f.Constraints(x, c, jac, &workspace);
  };
  // Where the closed loop has no eigendecomposition (GainFormulation::Constraints).
  problem.last_point_invalid = [&workspace] { return workspace.failed; };
  return problem;
}

// One solver run on the formulation from x0; with `radius` > 0 inside the
// box |x - x0|_inf <= radius (intersected with the bounds).
OptimizationResult SolveOnce(const NlpSolver& solver, const GainFormulation& f, const std::vector<double>& x0,
                             const SolverOptions& options, double radius = 0.0) {
  const int n = f.num_variables();
  if (static_cast<int>(x0.size()) != n) throw std::invalid_argument("SolveGainProblem: x0 has the wrong size");
  FormulationWorkspace workspace;
  NlpProblem problem = GainProblem(f, workspace);
  if (radius > 0.0) {
    for (int i = 0; i < n; ++i) {
      const size_t k = static_cast<size_t>(i);
      problem.lower[k] = std::max(problem.lower[k], x0[k] - radius);
      problem.upper[k] = std::min(problem.upper[k], x0[k] + radius);
    }
  }
  NlpOptions o;
  o.xtol_rel = options.relative_tolerance;
  o.ftol_rel = options.relative_tolerance;
  o.max_evaluations = options.max_evaluations;
  o.max_time_s = options.max_time_s;
  o.constraint_tolerance = 1e-9;
  // Derivative-free methods: start with steps of 10 % of the scaled variables.
  o.initial_step.assign(static_cast<size_t>(n), 0.1);
  o.control = options.control;
  o.progress_what = "optimizing (" + options.algorithm + ")";
  const NlpResult solved = solver.Solve(problem, x0, o);
  OptimizationResult r;
  r.solver = solver.display_name();
  r.x = solved.x;
  r.termination = solved.termination;
  r.ending = solved.ending;
  r.objective = solved.objective;
  r.iterations = solved.iterations;
  r.evaluations = workspace.evaluations;
  return r;
}

// f at x with s tight, and whether the rows hold there (to 1e-9); nullopt
// where the closed loop cannot be evaluated.
struct TightPoint {
  std::vector<double> x;
  double f = 0.0;
  bool feasible = false;
};
// The feasibility test of the polish; its closed-loop evaluations are added
// to *evaluations (the run's count includes them).
std::optional<TightPoint> Tight(const GainFormulation& f, const std::vector<double>& x, int* evaluations) {
  for (double v : x)
    if (!std::isfinite(v)) return std::nullopt;
  try {
    TightPoint t;
    t.x = f.WithTightSlack(x.data());
    t.f = f.Objective(t.x.data(), nullptr);
    FormulationWorkspace w;
    std::vector<double> c(static_cast<size_t>(f.num_constraints()));
    f.Constraints(t.x.data(), c.data(), nullptr, &w);
    *evaluations += w.evaluations;
    if (w.failed || !std::isfinite(t.f)) return std::nullopt;
    t.feasible = std::all_of(c.begin(), c.end(), [](double v) { return v <= 1e-9; });
    return t;
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

const OptionSchema<SolverOptions>& SolverOptionSchema() {
  using O = SolverOptions;
  static const OptionSchema<O> schema = {
      NumberOption("solver_tolerance", &O::relative_tolerance, Closed(1e-15, 0.1), "",
                   "the solver's relative tolerance on x and f"),
      IntegerOption("max_evaluations", &O::max_evaluations, 1, O::kMaxEvaluations,
                    "per start (NLopt: evaluations; Ipopt: iterations), shared by the restarts"),
      NumberOption("max_time_s", &O::max_time_s, OpenClosed(0.0, 1e5), "s", "per start: the solver's time cap"),
      IntegerOption("max_restarts", &O::max_restarts, 0, 10, "restarts after a solver error that moved"),
      IntegerOption("polish_steps", &O::polish_steps, 0, 1000, "trust-region polish runs after the solver"),
  };
  return schema;
}

bool SolverOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (!IsDesignSolver(algorithm)) {
    return fail("solver: unknown algorithm '" + algorithm + "' (" + DesignSolverList() + ")");
  }
  if (!CheckOptions(SolverOptionSchema(), *this, error)) return false;
  std::string inner;
  if (!kkt.IsValid(&inner)) return fail("kkt." + inner);
  return true;
}

SolverTraits SolverTraitsOf(const std::string& algorithm) {
  if (!IsDesignSolver(algorithm)) throw std::invalid_argument("solver: unknown algorithm '" + algorithm + "'");
  return MakeNlpSolver(algorithm)->traits();
}

std::string SolverDisplayName(const std::string& algorithm) { return MakeNlpSolver(algorithm)->display_name(); }

OptimizationResult SolveGainProblem(const GainFormulation& f, const SolverOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const std::unique_ptr<NlpSolver> solver = MakeNlpSolver(options.algorithm);
  const auto started = std::chrono::steady_clock::now();
  OptimizationResult total = SolveOnce(*solver, f, f.StartingPoint(), options);
  // Restart after a solver error, from where it ended, while it moves and
  // the budget lasts. A quasi-Newton method whose line search failed at a
  // kink often converges from there with a fresh Hessian approximation.
  for (int k = 0; k < options.max_restarts && total.ending == SolverEnding::kFailed; ++k) {
    const std::vector<double>& from = total.x;
    bool finite = true;
    for (double v : from) finite = finite && std::isfinite(v);
    if (!finite) break;
    SolverOptions o = options;
    o.max_evaluations = options.max_evaluations - total.iterations;
    o.max_time_s = options.max_time_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (o.max_evaluations < 1 || !(o.max_time_s > 0.0)) break;
    if (options.control && options.control->TimeUp()) break;
    const OptimizationResult next = SolveOnce(*solver, f, from, o);
    bool moved = false;
    for (size_t i = 0; i < from.size(); ++i) {
      if (std::abs(next.x[i] - from[i]) > 1e-12 * std::max(1.0, std::abs(from[i]))) moved = true;
    }
    total.termination += ", " + next.termination;
    total.iterations += next.iterations;
    total.evaluations += next.evaluations;
    ++total.restarts;
    total.ending = next.ending;
    total.x = next.x;
    total.objective = next.objective;
    if (!moved) break;  // the restart stayed where the last run ended
  }
  // The trust-region polish (SolverOptions::polish_steps): from a feasible
  // end, runs of the solver inside a box of radius r around the current
  // point, accepted when they end feasible with a lower f (s tight), r
  // doubled after a success and divided by 10 after a failure.
  if (options.polish_steps > 0) {
    std::optional<TightPoint> current = Tight(f, total.x, &total.evaluations);
    double radius = 1e-3;
    for (int step = 0; current && current->feasible && step < options.polish_steps && radius >= 1e-8; ++step) {
      SolverOptions o = options;
      o.max_evaluations = std::min(200, options.max_evaluations);
      o.max_time_s = options.max_time_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      if (!(o.max_time_s > 0.0) || (options.control && options.control->TimeUp())) break;
      const OptimizationResult next = SolveOnce(*solver, f, current->x, o, radius);
      ++total.polish_steps;
      total.iterations += next.iterations;
      total.evaluations += next.evaluations;
      const std::optional<TightPoint> candidate = Tight(f, next.x, &total.evaluations);
      if (candidate && candidate->feasible && candidate->f < current->f - 1e-12 * std::max(1.0, std::abs(current->f))) {
        current = candidate;
        total.x = candidate->x;
        total.objective = candidate->f;
        ++total.polish_accepted;
        radius *= 2.0;
      } else {
        radius /= 10.0;
      }
    }
  }
  // The engine's own word on where the last run ended: at the gains where
  // the solver ended, with the epigraph variable where their rows are just
  // met (the check is on the gains; how far the solver's s lagged is
  // reported beside it).
  bool finite = true;
  for (double v : total.x) finite = finite && std::isfinite(v);
  if (finite) {
    FormulationWorkspace workspace;
    try {
      const std::vector<double> tight = f.WithTightSlack(total.x.data());
      total.kkt = CheckKkt(GainProblem(f, workspace), tight, options.kkt);
      if (f.has_slack()) total.slack_lag = std::abs(tight[f.num_parameters()] - total.x[f.num_parameters()]);
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::exception&) {
      total.kkt = KktReport{};  // the closed loop cannot be evaluated there
    }
    total.evaluations += workspace.evaluations;
  }
  return total;
}

}  // namespace antenna
