// Ipopt behind NlpSolver: a TNLP over any NlpProblem with a dense Jacobian
// and the limited-memory Hessian. Kept in its own translation unit: the
// Ipopt headers are heavy. Not safe in two threads at once (MUMPS), which
// its traits say.
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <exception>
#include <stdexcept>

#include "design/nlp_solver.h"
#include "design/solver_families.h"

namespace antenna {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// L-BFGS pairs kept (Ipopt's default is 6: too few for 8 gains and a slack).
constexpr int kIpoptMemory = 30;
constexpr double kIpoptAcceptableObjectiveChange = 1e-8;
constexpr int kIpoptAcceptableIterations = 10;
constexpr double kIpoptInfinity = 2e19;  // Ipopt's nlp_lower/upper_bound_inf is 1e19

// Every callback runs the problem's functions under `Guard`: an exception
// is kept (and rethrown by Solve), the evaluation reported as failed and the
// next intermediate callback stops Ipopt (it would otherwise swallow it).
class NlpTnlp : public Ipopt::TNLP {
 public:
  NlpTnlp(const NlpProblem& problem, const std::vector<double>& x0, const NlpOptions& options)
      : problem_(problem), x0_(x0), options_(options), sign_(problem.maximize ? -1.0 : 1.0) {
    if (options.max_time_s > 0.0) {
      deadline_ = started_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(options.max_time_s));
    }
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = problem_.variables;
    m = problem_.inequalities;
    nnz_jac_g = n * m;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = problem_.lower.empty() ? -kIpoptInfinity : problem_.lower[static_cast<size_t>(i)];
      x_u[i] = problem_.upper.empty() ? kIpoptInfinity : problem_.upper[static_cast<size_t>(i)];
    }
    for (Index j = 0; j < m; ++j) {
      g_l[j] = -kIpoptInfinity;
      g_u[j] = 0.0;
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = x0_[static_cast<size_t>(i)];
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& obj) override {
    ++evaluations_;
    return Guard([&] { obj = sign_ * problem_.objective(x, nullptr); });
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    return Guard([&] {
      problem_.objective(x, grad);
      for (Index i = 0; i < n; ++i) grad[i] *= sign_;
    });
  }
  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    if (m == 0) return true;
    return Guard([&] { problem_.constraints(x, g, nullptr); }) && Valid();
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* i_row, Index* j_col, Number* values) override {
    if (values == nullptr) {
      Index k = 0;
      for (Index r = 0; r < m; ++r)
        for (Index c = 0; c < n; ++c, ++k) {
          i_row[k] = r;
          j_col[k] = c;
        }
      return true;
    }
    if (m == 0) return true;
    values_.resize(static_cast<size_t>(m));
    return Guard([&] { problem_.constraints(x, values_.data(), values); }) && Valid();
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x_.assign(x, x + n);
    objective_ = sign_ * obj_value;
  }
  // Ipopt 3.11 caps only CPU time, checked between iterations: the wall
  // clock (max_time_s), the job's time limit and the stop value are
  // checked here.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iteration, Number obj_value, Number inf_pr, Number,
                             Number, Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (error_) return false;
    if (const RunControl* control = options_.control) {
      if (control->TimeUp()) return false;
      if (!options_.progress_what.empty()) {
        control->Report(options_.progress_what, iteration, options_.max_evaluations, "iterations", started_);
      }
    }
    if (std::chrono::steady_clock::now() >= deadline_) return false;
    if (options_.stop_value && inf_pr <= kStopFeasibility &&
        (problem_.maximize ? sign_ * obj_value >= *options_.stop_value : obj_value <= *options_.stop_value)) {
      reached_stop_value_ = true;
      return false;
    }
    return true;
  }

  std::exception_ptr error_;
  bool reached_stop_value_ = false;
  int evaluations_ = 0;
  std::vector<double> x_;
  double objective_ = 0.0;

 private:
  // The stop value counts at a point this close to feasible (Ipopt's
  // acceptable constraint violation, below).
  static constexpr double kStopFeasibility = 1e-8;

  template <typename F>
  bool Guard(F&& f) {
    if (error_) return false;
    try {
      f();
      return true;
    } catch (...) {
      error_ = std::current_exception();
      return false;
    }
  }
  bool Valid() const { return !problem_.last_point_invalid || !problem_.last_point_invalid(); }

  const NlpProblem& problem_;
  const std::vector<double>& x0_;
  const NlpOptions& options_;
  const double sign_;
  std::vector<double> values_;
  const std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
};

std::string IpoptStatusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    default: return "Ipopt status " + std::to_string(static_cast<int>(status));
  }
}

class IpoptSolver : public NlpSolver {
 public:
  const std::string& name() const override { return name_; }
  std::string display_name() const override { return name_; }
  // MUMPS is not safe in several threads at once; Ipopt takes equality rows.
  SolverTraits traits() const override { return {false, false, true, true}; }

  NlpResult Solve(const NlpProblem& problem, const std::vector<double>& x0, const NlpOptions& options) const override {
    if (static_cast<int>(x0.size()) != problem.variables) throw std::invalid_argument("ipopt: x0 has the wrong size");
    Ipopt::SmartPtr<NlpTnlp> nlp = new NlpTnlp(problem, x0, options);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    Ipopt::SmartPtr<Ipopt::OptionsList> o = app->Options();
    o->SetStringValue("hessian_approximation", "limited-memory");
    o->SetIntegerValue("limited_memory_max_history", kIpoptMemory);
    o->SetStringValue("nlp_scaling_method", "gradient-based");
    o->SetNumericValue("tol", std::max(options.xtol_rel, options.ftol_rel));
    // The start is feasible and inside the box: keep it there.
    o->SetNumericValue("bound_push", 1e-6);
    o->SetNumericValue("bound_frac", 1e-6);
    // "Acceptable": feasible, complementary, and the objective unchanged to
    // kIpoptAcceptableObjectiveChange for kIpoptAcceptableIterations
    // iterations in a row (the analogue of NLopt's FTOL_REACHED). At a kink
    // of the constraints (coalescing eigenvalues, equal torque peaks) the
    // dual infeasibility of a quasi-Newton method does not go to zero, so
    // the overall NLP error is not part of it.
    o->SetNumericValue("acceptable_tol", 1e20);
    o->SetNumericValue("acceptable_dual_inf_tol", 1e20);
    o->SetNumericValue("acceptable_constr_viol_tol", 1e-8);
    o->SetNumericValue("acceptable_compl_inf_tol", 1e-6);
    o->SetNumericValue("acceptable_obj_change_tol", kIpoptAcceptableObjectiveChange);
    o->SetIntegerValue("acceptable_iter", kIpoptAcceptableIterations);
    o->SetIntegerValue("max_iter", options.max_evaluations);
    if (options.max_time_s > 0.0) o->SetNumericValue("max_cpu_time", options.max_time_s);
    o->SetIntegerValue("print_level", 0);
    o->SetStringValue("sb", "yes");
    NlpResult r;
    r.x = x0;
    if (app->Initialize() != Ipopt::Solve_Succeeded) {
      r.termination = "initialization failed";
      return r;
    }
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
    if (nlp->error_) std::rethrow_exception(nlp->error_);
    const bool converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level ||
                           (status == Ipopt::User_Requested_Stop && nlp->reached_stop_value_);
    r.ending = converged ? SolverEnding::kConverged
               : status == Ipopt::Maximum_Iterations_Exceeded || status == Ipopt::Maximum_CpuTime_Exceeded ||
                         status == Ipopt::User_Requested_Stop  // the wall clock or the time limit
                   ? SolverEnding::kBudgetExhausted
                   : SolverEnding::kFailed;
    r.termination = nlp->reached_stop_value_ ? "STOPVAL_REACHED" : IpoptStatusName(status);
    if (!nlp->x_.empty()) r.x = nlp->x_;
    r.objective = nlp->objective_;
    r.evaluations = nlp->evaluations_;
    r.iterations = Ipopt::IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
    return r;
  }

 private:
  const std::string name_ = "ipopt";
};

}  // namespace

std::unique_ptr<NlpSolver> MakeIpoptSolver(const std::string& name) {
  if (name != "ipopt") return nullptr;
  return std::make_unique<IpoptSolver>();
}

}  // namespace antenna
