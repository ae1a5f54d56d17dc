// The solver interface (design/nlp_solver.h) on a problem whose answer is
// known in closed form, for every solver of the registry.
#include "design/nlp_solver.h"

#include "design/kkt_check.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace antenna {
namespace {

// min (x - 1)^2 + (y - 2)^2  s.t.  x + y <= 2,  0 <= x, y <= 3: the
// projection of (1, 2) on the half plane, (0.5, 1.5), f = 0.5.
NlpProblem Projection() {
  NlpProblem p;
  p.variables = 2;
  p.lower = {0.0, 0.0};
  p.upper = {3.0, 3.0};
  p.objective = [](const double* x, double* g) {
    if (g) {
      g[0] = 2.0 * (x[0] - 1.0);
      g[1] = 2.0 * (x[1] - 2.0);
    }
    return (x[0] - 1.0) * (x[0] - 1.0) + (x[1] - 2.0) * (x[1] - 2.0);
  };
  p.inequalities = 1;
  p.constraints = [](const double* x, double* c, double* jac) {
    c[0] = x[0] + x[1] - 2.0;
    if (jac) jac[0] = jac[1] = 1.0;
  };
  return p;
}

// max -(x - 2)^2 on [0, 1]: the upper bound x = 1, f = -1.
NlpProblem BoundedParabola() {
  NlpProblem p;
  p.variables = 1;
  p.lower = {0.0};
  p.upper = {1.0};
  p.maximize = true;
  p.objective = [](const double* x, double* g) {
    if (g) g[0] = -2.0 * (x[0] - 2.0);
    return -(x[0] - 2.0) * (x[0] - 2.0);
  };
  return p;
}

NlpOptions Tight() {
  NlpOptions o;
  o.xtol_rel = 1e-10;
  o.ftol_rel = 1e-12;
  o.max_evaluations = 2000;
  o.initial_step = {0.1, 0.1};
  // The rows' rounding: x + y - 2 is 4e-16 at (0.5, 1.5) as SLSQP reaches
  // it; with a tolerance of 0 SLSQP ends ROUNDOFF_LIMITED beside it.
  o.constraint_tolerance = 1e-9;
  return o;
}

TEST(NlpSolver, EverySolverWithInequalitiesFindsTheProjection) {
  for (const std::string& name : NlpSolverNames()) {
    const std::unique_ptr<NlpSolver> solver = MakeNlpSolver(name);
    EXPECT_EQ(solver->name(), name);
    if (!solver->traits().inequality_constraints) continue;
    const NlpResult r = solver->Solve(Projection(), {0.2, 0.2}, Tight());
    SCOPED_TRACE(name + ": " + r.termination + " at " + std::to_string(r.x[0]) + ", " + std::to_string(r.x[1]) +
                 " after " + std::to_string(r.evaluations));
    EXPECT_EQ(r.ending, SolverEnding::kConverged);
    // 1e-4: COBYLA's trust region and Ipopt's barrier end within this of
    // the vertex-free optimum at these tolerances; the gradient SQP is far
    // closer.
    EXPECT_NEAR(r.x[0], 0.5, 1e-4);
    EXPECT_NEAR(r.x[1], 1.5, 1e-4);
    EXPECT_NEAR(r.objective, 0.5, 1e-4);
    EXPECT_GT(r.evaluations, 0);
    EXPECT_GT(r.iterations, 0);
  }
}

TEST(NlpSolver, MaximizeAndBoundsOnlyWithBobyqaAndIpopt) {
  const NlpProblem p = BoundedParabola();  // the bound x = 1, f = -1
  for (const char* name : {"LN_BOBYQA", "ipopt", "LD_SLSQP"}) {
    NlpOptions o = Tight();
    o.initial_step = {0.1};
    const NlpResult r = MakeNlpSolver(name)->Solve(p, {0.3}, o);
    SCOPED_TRACE(std::string(name) + ": " + r.termination);
    EXPECT_EQ(r.ending, SolverEnding::kConverged);
    EXPECT_NEAR(r.x[0], 1.0, 1e-6);
    EXPECT_NEAR(r.objective, -1.0, 1e-5);  // the maximized value, not its negative
  }
}

TEST(NlpSolver, AnExceptionInTheProblemIsRethrownByEverySolver) {
  for (const std::string& name : NlpSolverNames()) {
    NlpProblem p = Projection();
    int calls = 0;
    const auto inner = p.objective;
    p.objective = [&calls, inner](const double* x, double* g) {
      if (++calls > 3) throw std::runtime_error("model failed");
      return inner(x, g);
    };
    if (!MakeNlpSolver(name)->traits().inequality_constraints) p.inequalities = 0;
    SCOPED_TRACE(name);
    EXPECT_THROW(MakeNlpSolver(name)->Solve(p, {0.2, 0.2}, Tight()), std::runtime_error);
  }
}

TEST(NlpSolver, AStopByTheControlIsABudgetEnding) {
  RunControl control;
  control.set_time_limit_s(1e-9);  // up before the first evaluation
  for (const char* name : {"LD_SLSQP", "ipopt"}) {
    NlpOptions o = Tight();
    o.control = &control;
    const NlpResult r = MakeNlpSolver(name)->Solve(Projection(), {0.2, 0.2}, o);
    SCOPED_TRACE(std::string(name) + ": " + r.termination);
    EXPECT_EQ(r.ending, SolverEnding::kBudgetExhausted);
  }
}

TEST(NlpSolver, IpoptStepsBackFromAnInvalidPoint) {
  // Evaluable only for x + y <= 2.5; the unconstrained optimum (1, 2) lies
  // outside, the solution (0.5, 1.5) inside.
  NlpProblem p = Projection();
  bool invalid = false;
  const auto inner = p.constraints;
  p.constraints = [&](const double* x, double* c, double* jac) {
    invalid = x[0] + x[1] > 2.5;
    inner(x, c, jac);
  };
  p.last_point_invalid = [&invalid] { return invalid; };
  const NlpResult r = MakeNlpSolver("ipopt")->Solve(p, {0.2, 0.2}, Tight());
  EXPECT_EQ(r.ending, SolverEnding::kConverged) << r.termination;
  EXPECT_NEAR(r.x[0], 0.5, 1e-4);
}

TEST(NlpSolver, AnUnknownNameListsTheRegistry) {
  try {
    MakeNlpSolver("LD_NEWTON_MAGIC");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown solver 'LD_NEWTON_MAGIC'"), std::string::npos) << what;
    for (const std::string& name : NlpSolverNames()) EXPECT_NE(what.find(name), std::string::npos) << what;
  }
}

TEST(NlpSolver, ARoundingLimitEndsAtTheBestPointWithinTheTolerance) {
  // With a row tolerance of 0, SLSQP reaches (0.5, 1.5) where x + y - 2
  // rounds to +4.4e-16, ends ROUNDOFF_LIMITED and returns the best point
  // it saw whose row was <= 0: NLopt keeps that itself. The engine's
  // first-order check says that point is not an optimum.
  NlpOptions o = Tight();
  o.constraint_tolerance = 0.0;
  const NlpResult r = MakeNlpSolver("LD_SLSQP")->Solve(Projection(), {0.2, 0.2}, o);
  EXPECT_EQ(r.termination, "ROUNDOFF_LIMITED");
  EXPECT_LE(r.x[0] + r.x[1] - 2.0, 0.0);
  const KktReport kkt = CheckKkt(Projection(), r.x);
  EXPECT_TRUE(kkt.evaluated);
  EXPECT_FALSE(kkt.satisfied);
  EXPECT_GT(kkt.stationarity, 0.1);
  EXPECT_TRUE(CheckKkt(Projection(), {0.5, 1.5}).satisfied);
}

TEST(KktCheck, MultipliersOfTheProjection) {
  // At (0.5, 1.5): grad f = (-1, -1), the row's gradient (1, 1): lambda = 1.
  const KktReport at = CheckKkt(Projection(), {0.5, 1.5});
  EXPECT_TRUE(at.satisfied);
  EXPECT_EQ(at.active_rows, 1);
  EXPECT_EQ(at.active_bounds, 0);
  EXPECT_NEAR(at.largest_multiplier, 1.0, 1e-12);
  EXPECT_NEAR(at.stationarity, 0.0, 1e-12);
  // Beside it on the row, (0.6, 1.4): grad f = (-0.8, -1.2) is not normal
  // to the row; the best multiplier (1) leaves (0.2, -0.2), relative to
  // max(1, 1.2).
  const KktReport beside = CheckKkt(Projection(), {0.6, 1.4});
  EXPECT_FALSE(beside.satisfied);
  EXPECT_NEAR(beside.stationarity, 0.2 / 1.2, 1e-12);
  // Inside (no active row): the gradient stands unopposed.
  const KktReport inside = CheckKkt(Projection(), {0.2, 0.2});
  EXPECT_EQ(inside.active_rows, 0);
  EXPECT_FALSE(inside.satisfied);
  // Infeasible: the row is violated by 0.1 (the unconstrained optimum
  // direction, so only feasibility fails).
  const KktReport outside = CheckKkt(Projection(), {0.55, 1.55});
  EXPECT_NEAR(outside.max_violation, 0.1, 1e-12);
  EXPECT_FALSE(outside.satisfied);
}

TEST(KktCheck, ABoundOpposesTheGradientAndAMaximizationIsAMinimizationOfMinusF) {
  // At x = 1: d(-f)/dx = -2, opposed by the upper bound with nu = 2.
  const NlpProblem p = BoundedParabola();
  const KktReport at = CheckKkt(p, {1.0});
  EXPECT_TRUE(at.satisfied);
  EXPECT_EQ(at.active_bounds, 1);
  EXPECT_NEAR(at.largest_multiplier, 2.0, 1e-12);
  EXPECT_FALSE(CheckKkt(p, {0.5}).satisfied);
  // At the lower bound the gradient points the wrong way: not a KKT point.
  EXPECT_FALSE(CheckKkt(p, {0.0}).satisfied);
}

TEST(KktCheck, NonNegativeLeastSquaresAgainstEveryActiveSet) {
  // A random 6 x 4 problem: the NNLS solution equals the best of the 16
  // least-squares solutions on a subset whose entries are all >= 0.
  std::vector<double> a = {0.3, -1.2, 0.8, 0.1, 2.0, -0.4, 1.1, 0.2, -0.7, 0.9, 0.4, 1.5,
                           -0.2, 0.6, 1.3, -1.0, 0.5, 0.7, 0.9, -0.3, 0.2, 1.4, -0.8, 0.6};
  const std::vector<double> b = {1.0, -2.0, 0.5, 3.0, -1.0, 0.7};
  const std::vector<double> z = NonNegativeLeastSquares(a, 6, 4, b);
  const Eigen::Map<const Eigen::MatrixXd> A(a.data(), 6, 4);
  const Eigen::Map<const Eigen::VectorXd> B(b.data(), 6);
  double best = std::numeric_limits<double>::infinity();
  for (int mask = 0; mask < 16; ++mask) {
    std::vector<int> cols;
    for (int j = 0; j < 4; ++j)
      if (mask & (1 << j)) cols.push_back(j);
    Eigen::MatrixXd sub(6, static_cast<int>(cols.size()));
    for (size_t k = 0; k < cols.size(); ++k) sub.col(static_cast<int>(k)) = A.col(cols[k]);
    const Eigen::VectorXd zs = cols.empty() ? Eigen::VectorXd() : Eigen::VectorXd(sub.colPivHouseholderQr().solve(B));
    if (zs.size() > 0 && zs.minCoeff() < 0.0) continue;
    const double res = cols.empty() ? B.norm() : (sub * zs - B).norm();
    best = std::min(best, res);
  }
  for (double v : z) EXPECT_GE(v, 0.0);
  const Eigen::Map<const Eigen::VectorXd> Z(z.data(), 4);
  EXPECT_NEAR((A * Z - B).norm(), best, 1e-12);
}

}  // namespace
}  // namespace antenna
