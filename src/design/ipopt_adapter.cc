// Ipopt adapter for GainFormulation (TNLP, dense Jacobian, L-BFGS Hessian).
// Kept in its own translation unit: the Ipopt headers are heavy.
#include "design/ipopt_adapter.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <chrono>


namespace antenna {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class GainTnlp : public Ipopt::TNLP {
 public:
  GainTnlp(const GainFormulation& f, const std::vector<double>& x0) : f_(f), x0_(x0) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = f_.num_variables();
    m = f_.num_constraints();
    nnz_jac_g = n * m;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    const std::vector<double> lb = f_.LowerBounds(), ub = f_.UpperBounds();
    for (Index i = 0; i < n; ++i) {
      x_l[i] = lb[i];
      x_u[i] = ub[i];
    }
    for (Index j = 0; j < m; ++j) {
      g_l[j] = -2e19;  // Ipopt's -infinity
      g_u[j] = 0.0;
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = x0_[i];
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& obj) override {
    obj = f_.Objective(x, nullptr);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    f_.Objective(x, grad);
    return true;
  }
  // An x where the closed loop cannot be evaluated is reported as such:
  // Ipopt then shortens the step.
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    f_.Constraints(x, g, nullptr, &workspace_);
    return !workspace_.failed;
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* i_row, Index* j_col,
                  Number* values) override {
    if (values == nullptr) {
      Index k = 0;
      for (Index r = 0; r < m; ++r)
        for (Index c = 0; c < n; ++c, ++k) {
          i_row[k] = r;
          j_col[k] = c;
        }
      return true;
    }
    std::vector<double> c(m);
    f_.Constraints(x, c.data(), values, &workspace_);
    return !workspace_.failed;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    x_.assign(x, x + n);
    objective_ = obj_value;
  }
  // Ipopt 3.11 caps only CPU time, checked between iterations: the wall
  // clock (max_time_s) and the job's time limit are checked here.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number, Number, Number,
                             Number, Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (control_ && control_->TimeUp()) return false;
    return std::chrono::steady_clock::now() < deadline_;
  }
  void set_limits(const RunControl* control, double max_time_s) {
    control_ = control;
    deadline_ = std::chrono::steady_clock::now() +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(max_time_s));
  }

  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
  std::vector<double> x_;
  double objective_ = 0.0;
  FormulationWorkspace workspace_;

 private:
  const GainFormulation& f_;
  std::vector<double> x0_;
  const RunControl* control_ = nullptr;
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
};

// L-BFGS pairs kept (Ipopt's default is 6: too few for 8 gains and a slack).
constexpr int kIpoptMemory = 30;
constexpr double kIpoptAcceptableObjectiveChange = 1e-8;
constexpr int kIpoptAcceptableIterations = 10;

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

}  // namespace

OptimizationResult SolveWithIpopt(const GainFormulation& f, const std::vector<double>& x0,
                                  const SolverOptions& options) {
  if (static_cast<int>(x0.size()) != f.num_variables()) {
    throw std::invalid_argument("SolveWithIpopt: x0 has the wrong size");
  }
  Ipopt::SmartPtr<GainTnlp> nlp = new GainTnlp(f, x0);
  nlp->set_limits(options.control, options.max_time_s);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::SmartPtr<Ipopt::OptionsList> o = app->Options();
  o->SetStringValue("hessian_approximation", "limited-memory");
  o->SetIntegerValue("limited_memory_max_history", kIpoptMemory);
  o->SetStringValue("nlp_scaling_method", "gradient-based");
  o->SetNumericValue("tol", options.relative_tolerance);
  // The start is feasible and inside the box: keep it there.
  o->SetNumericValue("bound_push", 1e-6);
  o->SetNumericValue("bound_frac", 1e-6);
  // "Acceptable": feasible, complementary, and the objective unchanged to
  // kIpoptAcceptableObjectiveChange for kIpoptAcceptableIterations
  // iterations in a row (the analogue of NLopt's FTOL_REACHED). At a kink of
  // the constraints (coalescing eigenvalues, equal torque peaks) the dual
  // infeasibility of a quasi-Newton method does not go to zero, so the
  // overall NLP error is not part of it.
  o->SetNumericValue("acceptable_tol", 1e20);
  o->SetNumericValue("acceptable_dual_inf_tol", 1e20);
  o->SetNumericValue("acceptable_constr_viol_tol", 1e-8);
  o->SetNumericValue("acceptable_compl_inf_tol", 1e-6);
  o->SetNumericValue("acceptable_obj_change_tol", kIpoptAcceptableObjectiveChange);
  o->SetIntegerValue("acceptable_iter", kIpoptAcceptableIterations);
  o->SetIntegerValue("max_iter", options.max_evaluations);
  o->SetNumericValue("max_cpu_time", options.max_time_s);
  o->SetIntegerValue("print_level", 0);
  o->SetStringValue("sb", "yes");
  OptimizationResult r;
  r.solver = "ipopt";
  r.x = x0;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    r.termination = "initialization failed";
    return r;
  }
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  const bool converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  r.ending = converged ? SolverEnding::kConverged
             : status == Ipopt::Maximum_Iterations_Exceeded || status == Ipopt::Maximum_CpuTime_Exceeded ||
                       status == Ipopt::User_Requested_Stop  // the wall clock or the time limit
                 ? SolverEnding::kBudgetExhausted
                 : SolverEnding::kFailed;
  r.termination = IpoptStatusName(status);
  if (!nlp->x_.empty()) r.x = nlp->x_;
  r.objective = nlp->objective_;
  r.iterations = Ipopt::IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
  r.evaluations = nlp->workspace_.evaluations;
  return r;
}

}  // namespace antenna
