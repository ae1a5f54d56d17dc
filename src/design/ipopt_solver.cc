// Ipopt adapter for GainFormulation (TNLP, dense Jacobian, L-BFGS Hessian).
// Kept in its own translation unit: the Ipopt headers are heavy.
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "design/formulation.h"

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
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    f_.Constraints(x, g, nullptr);
    return true;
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
    f_.Constraints(x, c.data(), values);
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    x_.assign(x, x + n);
    objective_ = obj_value;
  }

  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
  std::vector<double> x_;
  double objective_ = 0.0;

 private:
  const GainFormulation& f_;
  std::vector<double> x0_;
};

}  // namespace

OptimizationResult SolveWithIpopt(const GainFormulation& f, const std::vector<double>& x0,
                                  const SolverOptions& options) {
  Ipopt::SmartPtr<GainTnlp> nlp = new GainTnlp(f, x0);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", options.relative_tolerance);
  app->Options()->SetIntegerValue("max_iter", options.max_evaluations);
  app->Options()->SetNumericValue("max_cpu_time", options.max_time_s);
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  OptimizationResult r;
  r.solver = "ipopt";
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    r.termination = "initialization failed";
    r.x = x0;
    return r;
  }
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  r.solver_success = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  r.ending = r.solver_success ? SolverEnding::kConverged
             : status == Ipopt::Maximum_Iterations_Exceeded || status == Ipopt::Maximum_CpuTime_Exceeded
                 ? SolverEnding::kBudgetExhausted
                 : SolverEnding::kFailed;
  r.termination = status == Ipopt::Solve_Succeeded ? "Solve_Succeeded"
                  : status == Ipopt::Solved_To_Acceptable_Level ? "Solved_To_Acceptable_Level"
                  : status == Ipopt::Maximum_Iterations_Exceeded ? "Maximum_Iterations_Exceeded"
                  : status == Ipopt::Infeasible_Problem_Detected ? "Infeasible_Problem_Detected"
                  : status == Ipopt::Maximum_CpuTime_Exceeded ? "Maximum_CpuTime_Exceeded"
                  : "Ipopt status " + std::to_string(static_cast<int>(status));
  r.x = nlp->x_.empty() ? x0 : nlp->x_;
  r.objective = nlp->objective_;
  r.iterations = Ipopt::IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
  r.evaluations = f.evaluations();
  return r;
}

}  // namespace antenna
