#include "fe/sparse_modes.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <Eigen/CholmodSupport>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

namespace antenna {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// CHOLMOD reports a failed factorization on stderr by default; here it is a
// typed termination (kShiftSingular) and the CLI's one line.
void Quiet(cholmod_common* common) {
  common->print = 0;
  common->error_handler = nullptr;
}

// y = (K - sigma M)^-1 x, the OpType of SymGEigsShiftSolver in shift-invert
// mode. The factor is made once by set_shift.
class CholmodShiftInvert {
 public:
  using Scalar = double;
  CholmodShiftInvert(const SparseMatrixd& k, const SparseMatrixd& m, const RunControl* control)
      : k_(k), m_(m), control_(control) {}
  Eigen::Index rows() const { return k_.rows(); }
  Eigen::Index cols() const { return k_.cols(); }

  void set_shift(double sigma) {
    const auto start = std::chrono::steady_clock::now();
    // Symmetric diagonal scaling, A_s = S A S with S = diag(A)^-1/2: the
    // deflections [m] and slopes [rad] of the beam differ in scale by h, and
    // without it the lowest frequencies of a fine mesh lose digits to the
    // factor's rounding (measured: 1.8e-7 relative on omega1 at 256
    // elements; 1e-11 with the scaling).
    SparseMatrixd a = k_ - sigma * m_;
    scale_ = a.diagonal().cwiseAbs().cwiseMax(std::numeric_limits<double>::min()).cwiseSqrt().cwiseInverse();
    a = scale_.asDiagonal() * a * scale_.asDiagonal();
    bool ok = false;
    if (sigma < 0.0) {
      llt_ = std::make_unique<Eigen::CholmodSupernodalLLT<SparseMatrixd, Eigen::Lower>>();
      Quiet(&llt_->cholmod());
      llt_->compute(a);
      ok = llt_->info() == Eigen::Success;
    } else {
      ldlt_ = std::make_unique<Eigen::CholmodSimplicialLDLT<SparseMatrixd, Eigen::Lower>>();
      Quiet(&ldlt_->cholmod());
      ldlt_->compute(a);
      ok = ldlt_->info() == Eigen::Success;
      if (ok) {
        // An exactly singular K - sigma M gives a zero pivot, which CHOLMOD's
        // LDL^T does not report: probe the factor with a solve.
        const Eigen::VectorXd probe = ldlt_->solve(Eigen::VectorXd::Ones(a.rows()));
        ok = probe.allFinite();
      }
    }
    factor_seconds_ = Seconds(start);
    if (!ok) throw std::domain_error("K - sigma M cannot be factored");
  }

  void perform_op(const double* x_in, double* y_out) const {
    if (control_ && control_->TimeUp()) throw TimeLimitReached{};  // unwinds through Spectra's compute
    Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    const Eigen::VectorXd xs = scale_.cwiseProduct(x);
    if (llt_) {
      y = scale_.cwiseProduct(llt_->solve(xs));
    } else {
      y = scale_.cwiseProduct(ldlt_->solve(xs));
    }
  }
  double factor_seconds() const { return factor_seconds_; }

 private:
  const SparseMatrixd& k_;
  const SparseMatrixd& m_;
  const RunControl* control_;
  std::unique_ptr<Eigen::CholmodSupernodalLLT<SparseMatrixd, Eigen::Lower>> llt_;
  std::unique_ptr<Eigen::CholmodSimplicialLDLT<SparseMatrixd, Eigen::Lower>> ldlt_;
  Eigen::VectorXd scale_;
  double factor_seconds_ = 0.0;
};

}  // namespace

bool SparseModesOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (modes < 1 || modes > kMaxSparseModes)
    return fail("modes: must be between 1 and " + std::to_string(kMaxSparseModes));
  if (!std::isfinite(shift_rad2_per_s2) || std::abs(shift_rad2_per_s2) > 1e12)
    return fail("shift_rad2_per_s2: must be finite, |sigma| <= 1e12");
  if (subspace != 0 && (subspace <= modes || subspace > 100000))
    return fail("subspace: must be 0 (automatic) or between modes + 1 and 100000");
  if (max_iterations < 1 || max_iterations > 100000)
    return fail("max_iterations: must be between 1 and 100000");
  if (!(tolerance > 0.0 && tolerance <= 1e-3)) return fail("tolerance: must be in (0, 1e-3]");
  return true;
}

SparseModes LowestModes(const SparseMatrixd& k, const SparseMatrixd& m, const SparseModesOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const Eigen::Index n = k.rows();
  if (k.cols() != n || m.rows() != n || m.cols() != n)
    throw std::invalid_argument("K and M must be square and of one size");
  if (options.modes >= n)
    throw std::invalid_argument("modes: " + std::to_string(options.modes) + " asked for, the model has only " +
                                std::to_string(n) + " coordinates (at most " + std::to_string(n - 1) + ")");
  const int nev = options.modes;
  int ncv = options.subspace > 0 ? options.subspace : std::max(2 * nev + 1, nev + 20);
  ncv = static_cast<int>(std::min<Eigen::Index>(ncv, n));

  SparseModes out;
  CholmodShiftInvert op(k, m, options.control);
  Spectra::SparseSymMatProd<double> bop(m);
  const double sigma = options.shift_rad2_per_s2;
  std::unique_ptr<Spectra::SymGEigsShiftSolver<CholmodShiftInvert, Spectra::SparseSymMatProd<double>,
                                               Spectra::GEigsMode::ShiftInvert>>
      solver;
  try {
    solver = std::make_unique<Spectra::SymGEigsShiftSolver<CholmodShiftInvert, Spectra::SparseSymMatProd<double>,
                                                           Spectra::GEigsMode::ShiftInvert>>(op, bop, nev, ncv,
                                                                                               sigma);
  } catch (const std::domain_error&) {
    out.termination = SparseModesTermination::kShiftSingular;
    out.factor_seconds = op.factor_seconds();
    return out;
  }
  out.factor_seconds = op.factor_seconds();
  const auto start = std::chrono::steady_clock::now();
  solver->init();
  // LargestMagn of 1/(lambda - sigma): the eigenvalues nearest sigma.
  const Eigen::Index converged =
      solver->compute(Spectra::SortRule::LargestMagn, options.max_iterations, options.tolerance,
                      Spectra::SortRule::SmallestAlge);
  out.solve_seconds = Seconds(start);
  out.iterations = static_cast<int>(solver->num_iterations());
  out.operations = static_cast<int>(solver->num_operations());
  if (solver->info() == Spectra::CompInfo::NotConverging || converged < nev) {
    out.termination = SparseModesTermination::kNotConverged;
    return out;
  }
  if (solver->info() != Spectra::CompInfo::Successful) {
    out.termination = SparseModesTermination::kNumericalIssue;
    return out;
  }
  out.eigenvalues = solver->eigenvalues();
  out.vectors = solver->eigenvectors();
  // Ascending omega^2 (SmallestAlge sorts that way already; make it certain).
  std::vector<int> order(nev);
  for (int i = 0; i < nev; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return out.eigenvalues(a) < out.eigenvalues(b); });
  Eigen::VectorXd values(nev);
  Eigen::MatrixXd vectors(n, nev);
  for (int i = 0; i < nev; ++i) {
    values(i) = out.eigenvalues(order[i]);
    vectors.col(i) = out.vectors.col(order[i]);
  }
  out.eigenvalues = values;
  out.vectors = vectors;
  // Residuals relative to (|K|_1 + |lambda| |M|_1) |phi|: meaningful for a
  // rigid-body mode too, where K phi and lambda are both rounding.
  auto norm1 = [](const SparseMatrixd& a) {
    double best = 0.0;
    for (int col = 0; col < a.outerSize(); ++col) {
      double sum = 0.0;
      for (SparseMatrixd::InnerIterator it(a, col); it; ++it) sum += std::abs(it.value());
      best = std::max(best, sum);
    }
    return best;
  };
  const double k1 = norm1(k), m1 = norm1(m);
  for (int i = 0; i < nev; ++i) {
    Eigen::VectorXd phi = out.vectors.col(i);
    const double norm = std::sqrt(phi.dot(m * phi));
    Eigen::Index at = 0;
    phi.cwiseAbs().maxCoeff(&at);
    phi *= (phi(at) < 0.0 ? -1.0 : 1.0) / norm;
    out.vectors.col(i) = phi;
    const Eigen::VectorXd kphi = k * phi, mphi = m * phi;
    const double lambda = out.eigenvalues(i);
    const double residual = (kphi - lambda * mphi).norm() / ((k1 + std::abs(lambda) * m1) * phi.norm());
    out.max_relative_residual = std::max(out.max_relative_residual, residual);
  }
  if (!out.eigenvalues.allFinite() || !out.vectors.allFinite()) {
    out.termination = SparseModesTermination::kNumericalIssue;
    return out;
  }
  // A shift on an eigenvalue factors in floating point (a pivot of rounding
  // size, not zero) and the iteration converges to it: refuse it all the same,
  // the factor is then noise.
  // (1e-10 rad^2/s^2 at |sigma| <= 1: omega = 1e-5 rad/s, a period of a week.)
  if ((out.eigenvalues.array() - sigma).abs().minCoeff() <= 1e-10 * std::max(1.0, std::abs(sigma))) {
    out.termination = SparseModesTermination::kShiftSingular;
    return out;
  }
  out.termination = SparseModesTermination::kConverged;
  return out;
}

}  // namespace antenna
