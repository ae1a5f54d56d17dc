#include "design/kkt_check.h"

#include <functional>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace antenna {

const OptionSchema<KktOptions>& KktOptionSchema() {
  using O = KktOptions;
  static const OptionSchema<O> schema = {
      NumberOption("active_tolerance", &O::active_tolerance, Closed(0.0, 1.0), "",
                   "a row with c >= -this, or a variable this near a bound (relative), is active"),
      NumberOption("feasibility_tolerance", &O::feasibility_tolerance, Closed(0.0, 1.0), "",
                   "a KKT point's largest row is at most this"),
      NumberOption("stationarity_tolerance", &O::stationarity_tolerance, Open(0.0, 1.0), "",
                   "a KKT point's stationarity residual (relative to the gradient) is at most this"),
  };
  return schema;
}

bool KktOptions::IsValid(std::string* error) const { return CheckOptions(KktOptionSchema(), *this, error); }

std::vector<double> NonNegativeLeastSquares(const std::vector<double>& a_column_major, int rows, int cols,
                                            const std::vector<double>& b_in) {
  if (rows < 0 || cols < 0 || a_column_major.size() != static_cast<size_t>(rows) * static_cast<size_t>(cols) ||
      b_in.size() != static_cast<size_t>(rows)) {
    throw std::invalid_argument("NonNegativeLeastSquares: sizes do not match");
  }
  if (rows == 0 || cols == 0) return std::vector<double>(static_cast<size_t>(cols), 0.0);
  const Eigen::Map<const Eigen::MatrixXd> a(a_column_major.data(), rows, cols);
  const Eigen::Map<const Eigen::VectorXd> b(b_in.data(), rows);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(cols);
  std::vector<bool> passive(static_cast<size_t>(cols), false);
  const double tol = 1e-12 * std::max(1.0, a.cwiseAbs().maxCoeff()) * std::max(1.0, b.cwiseAbs().maxCoeff());
  // The least-squares solution on the passive set (zero elsewhere).
  const auto solve_passive = [&]() {
    std::vector<int> p;
    for (int j = 0; j < cols; ++j)
      if (passive[static_cast<size_t>(j)]) p.push_back(j);
    Eigen::MatrixXd ap(rows, static_cast<int>(p.size()));
    for (size_t k = 0; k < p.size(); ++k) ap.col(static_cast<int>(k)) = a.col(p[k]);
    const Eigen::VectorXd zp = ap.completeOrthogonalDecomposition().solve(b);
    Eigen::VectorXd s = Eigen::VectorXd::Zero(cols);
    for (size_t k = 0; k < p.size(); ++k) s(p[k]) = zp(static_cast<int>(k));
    return s;
  };
  // At most 3 n outer steps (each adds one index; the inner loop removes).
  for (int outer = 0; outer < 3 * cols + 3; ++outer) {
    const Eigen::VectorXd w = a.transpose() * (b - a * z);
    int enter = -1;
    double best = tol;
    for (int j = 0; j < cols; ++j) {
      if (!passive[static_cast<size_t>(j)] && w(j) > best) {
        best = w(j);
        enter = j;
      }
    }
    if (enter < 0) break;  // the dual is non-positive on the active set: optimal
    passive[static_cast<size_t>(enter)] = true;
    for (int inner = 0; inner <= cols; ++inner) {
      const Eigen::VectorXd s = solve_passive();
      double alpha = 1.0;
      bool all_positive = true;
      for (int j = 0; j < cols; ++j) {
        if (passive[static_cast<size_t>(j)] && s(j) <= 0.0) {
          all_positive = false;
          alpha = std::min(alpha, z(j) / (z(j) - s(j)));
        }
      }
      if (all_positive) {
        z = s;
        break;
      }
      z += alpha * (s - z);
      for (int j = 0; j < cols; ++j) {
        if (passive[static_cast<size_t>(j)] && z(j) <= tol) {
          passive[static_cast<size_t>(j)] = false;
          z(j) = 0.0;
        }
      }
    }
  }
  return std::vector<double>(z.data(), z.data() + cols);
}

KktReport CheckKkt(const NlpProblem& problem, const std::vector<double>& x, const KktOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const int n = problem.variables, m = problem.inequalities;
  if (static_cast<int>(x.size()) != n) throw std::invalid_argument("CheckKkt: x has the wrong size");
  KktReport r;
  std::vector<double> grad(static_cast<size_t>(n), 0.0), c(static_cast<size_t>(m), 0.0),
      jac(static_cast<size_t>(m) * static_cast<size_t>(n), 0.0);
  const double f = problem.objective(x.data(), grad.data());
  if (m > 0) problem.constraints(x.data(), c.data(), jac.data());
  if (!std::isfinite(f) || (problem.last_point_invalid && problem.last_point_invalid())) return r;
  for (double v : grad)
    if (!std::isfinite(v)) return r;
  r.evaluated = true;
  const double sign = problem.maximize ? -1.0 : 1.0;  // minimize sign f
  for (double& g : grad) g *= sign;
  r.largest_row = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < m; ++i) r.largest_row = std::max(r.largest_row, c[static_cast<size_t>(i)]);
  r.max_violation = std::max(0.0, r.largest_row);
  r.largest_rows = c;
  const size_t shown = std::min<size_t>(6, r.largest_rows.size());
  std::partial_sort(r.largest_rows.begin(), r.largest_rows.begin() + static_cast<std::ptrdiff_t>(shown),
                    r.largest_rows.end(), std::greater<double>());
  r.largest_rows.resize(shown);
  // The columns: grad c_i of the active rows, -e_j at an active lower
  // bound, +e_j at an active upper bound.
  std::vector<double> columns;
  const auto add = [&](const double* v) { columns.insert(columns.end(), v, v + n); };
  for (int i = 0; i < m; ++i) {
    if (c[static_cast<size_t>(i)] >= -options.active_tolerance) {
      add(&jac[static_cast<size_t>(i) * static_cast<size_t>(n)]);
      ++r.active_rows;
    }
  }
  std::vector<double> e(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) {
    const size_t k = static_cast<size_t>(j);
    for (int side = 0; side < 2; ++side) {
      const std::vector<double>& bound = side == 0 ? problem.lower : problem.upper;
      if (bound.empty() || !std::isfinite(bound[k])) continue;
      if (std::abs(x[k] - bound[k]) > options.active_tolerance * std::max(1.0, std::abs(bound[k]))) continue;
      std::fill(e.begin(), e.end(), 0.0);
      e[k] = side == 0 ? -1.0 : 1.0;
      add(e.data());
      ++r.active_bounds;
    }
  }
  const int cols = r.active_rows + r.active_bounds;
  std::vector<double> minus_grad(grad.size());
  for (size_t k = 0; k < grad.size(); ++k) minus_grad[k] = -grad[k];
  const std::vector<double> lambda = NonNegativeLeastSquares(columns, n, cols, minus_grad);
  std::vector<double> residual = grad;
  for (int k = 0; k < cols; ++k) {
    r.largest_multiplier = std::max(r.largest_multiplier, lambda[static_cast<size_t>(k)]);
    for (int j = 0; j < n; ++j) {
      residual[static_cast<size_t>(j)] +=
          lambda[static_cast<size_t>(k)] * columns[static_cast<size_t>(k) * static_cast<size_t>(n) + static_cast<size_t>(j)];
    }
  }
  double res = 0.0;
  for (size_t k = 0; k < grad.size(); ++k) {
    r.gradient_norm = std::max(r.gradient_norm, std::abs(grad[k]));
    res = std::max(res, std::abs(residual[k]));
  }
  r.stationarity = res / std::max(r.gradient_norm, 1.0);
  r.satisfied = r.max_violation <= options.feasibility_tolerance && r.stationarity <= options.stationarity_tolerance;
  return r;
}

}  // namespace antenna
