#include "linear/eigen_analysis.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace antenna {

const char* ToString(ModeKind kind) {
  switch (kind) {
    case ModeKind::kOscillatory: return "oscillatory";
    case ModeKind::kRigidBody: return "rigid_body";
    case ModeKind::kReal: return "real";
  }
  return "unknown";
}

bool EigenAnalysisOptions::IsValid(std::string* error) const {
  if (!(zero_tolerance_relative > 0.0 && zero_tolerance_relative < 1.0)) {
    if (error) *error = "zero_tolerance_relative must be in (0, 1)";
    return false;
  }
  if (!(min_eigenvector_rcond > 0.0 && min_eigenvector_rcond < 1.0)) {
    if (error) *error = "min_eigenvector_rcond must be in (0, 1)";
    return false;
  }
  return true;
}

namespace {

// Scales a vector so that its largest entry is exactly 1.
Eigen::VectorXcd UnitPeak(const Eigen::VectorXcd& v) {
  Eigen::Index peak = 0;
  v.cwiseAbs().maxCoeff(&peak);
  if (std::abs(v(peak)) == 0.0) return v;
  return v / v(peak);
}

// The computation at a compile-time size N: 8 for the 4-DOF model, so that
// neither the eigensolver nor the factorisations allocate (about 2.5 times
// faster than Eigen::Dynamic at 8x8); Eigen::Dynamic for any other size.
template <int N>
ModalAnalysis AnalyzeModesAtSize(const Eigen::MatrixXd& a_in, const Eigen::MatrixXd& b_in,
                                 const EigenAnalysisOptions& options) {
  using MatR = Eigen::Matrix<double, N, N>;
  using MatC = Eigen::Matrix<std::complex<double>, N, N>;
  const MatR a = a_in, b = b_in;
  const Eigen::Index n2 = a.rows();
  const Eigen::FullPivLU<MatR> a_lu(a);
  if (!a_lu.isInvertible()) throw std::invalid_argument("AnalyzeModes: A is singular");
  const MatR s = a_lu.solve(b);  // A^-1 B (4.23)

  Eigen::EigenSolver<MatR> solver(s);
  if (solver.info() != Eigen::Success) {
    throw std::runtime_error("AnalyzeModes: the eigenvalue iteration did not converge");
  }
  const auto& values = solver.eigenvalues();
  const MatC vectors = solver.eigenvectors();

  std::vector<int> order(n2);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int i, int j) {
    if (values(i).imag() != values(j).imag()) return values(i).imag() < values(j).imag();
    return values(i).real() < values(j).real();
  });

  ModalAnalysis out;
  out.eigenvalues.resize(n2);
  out.right.resize(n2, n2);
  for (Eigen::Index k = 0; k < n2; ++k) {
    out.eigenvalues(k) = values(order[k]);
    out.right.col(k) = vectors.col(order[k]);
  }
  out.real_part_sum = out.eigenvalues.real().sum();
  const double scale = std::max(1.0, out.eigenvalues.cwiseAbs().maxCoeff());
  out.zero_tolerance = options.zero_tolerance_relative * scale;

  // Left eigenvectors: rows w_k of V^-1 are the left eigenvectors of A^-1 B
  // with w_k phi_j = delta_kj; then psi_k = A^-T w_k^T gives psi^T A phi = 1.
  // A defective V has no inverse: solve (A^-1 B)^T separately and match.
  const MatC a_c = a.template cast<std::complex<double>>();
  const MatC right = out.right;
  const Eigen::PartialPivLU<MatC> v_lu(right);
  MatC w(n2, n2);  // columns: left eigenvectors of A^-1 B
  // The reciprocal L1 condition number 1 / (|V|_1 |V^-1|_1), computed
  // exactly (V is 8x8): Eigen 3.4.0's complex rcond() estimator reads past
  // its buffer (AddressSanitizer, -O1). A singular V gives NaN: not above.
  const MatC v_inverse = v_lu.inverse();
  const double rcond = 1.0 / (right.cwiseAbs().colwise().sum().maxCoeff() *
                              v_inverse.cwiseAbs().colwise().sum().maxCoeff());
  if (rcond > options.min_eigenvector_rcond) {
    w = v_inverse.transpose();
  } else {
    Eigen::EigenSolver<MatR> left_solver(s.transpose());
    const Eigen::VectorXcd mu = left_solver.eigenvalues();
    std::vector<bool> used(n2, false);
    for (Eigen::Index k = 0; k < n2; ++k) {
      Eigen::Index best = -1;
      for (Eigen::Index j = 0; j < n2; ++j) {
        if (used[j]) continue;
        if (best < 0 || std::abs(mu(j) - out.eigenvalues(k)) <
                            std::abs(mu(best) - out.eigenvalues(k))) {
          best = j;
        }
      }
      used[best] = true;
      w.col(k) = left_solver.eigenvectors().col(best);
    }
  }
  // psi = A^-T w, with the real factorisation of A applied to both parts.
  const MatR psi_re = a_lu.transpose().solve(w.real().eval());
  const MatR psi_im = a_lu.transpose().solve(w.imag().eval());
  MatC psi_raw(n2, n2);
  psi_raw.real() = psi_re;
  psi_raw.imag() = psi_im;
  out.left.resize(n2, n2);
  out.normalized.assign(n2, false);
  for (Eigen::Index k = 0; k < n2; ++k) {
    const auto a_phi = (a_c * right.col(k)).eval();
    const std::complex<double> s_k = psi_raw.col(k).transpose() * a_phi;
    const double size = psi_raw.col(k).norm() * a_phi.norm();
    if (std::abs(s_k) > 1e-8 * size) {
      out.left.col(k) = psi_raw.col(k) / s_k;
      out.normalized[k] = true;
    } else {
      out.left.col(k) = psi_raw.col(k);
    }
  }

  // Group into modes: conjugate pairs, and pairs of real eigenvalues.
  const Eigen::Index n = n2 / 2;
  std::vector<int> reals;
  for (Eigen::Index k = 0; k < n2; ++k) {
    const std::complex<double> l = out.eigenvalues(k);
    if (std::abs(l) <= out.zero_tolerance || l.imag() == 0.0) {
      reals.push_back(static_cast<int>(k));
    } else if (l.imag() > 0.0) {
      Mode m;
      m.kind = ModeKind::kOscillatory;
      m.eigenvalue = l;
      m.omega_rad_s = l.imag();
      m.natural_frequency_rad_s = std::abs(l);
      m.damping_ratio = DampingRatio(l);
      m.index = static_cast<int>(k);
      // The partner is the conjugate: mirror position in the sorted order.
      Eigen::Index partner = 0;
      (out.eigenvalues.array() - std::conj(l)).abs().minCoeff(&partner);
      m.partner_index = static_cast<int>(partner);
      m.shape = UnitPeak(out.right.col(k).head(n));
      out.modes.push_back(m);
    }
  }
  std::sort(reals.begin(), reals.end(), [&](int i, int j) {
    return std::abs(out.eigenvalues(i)) < std::abs(out.eigenvalues(j));
  });
  for (size_t r = 0; r + 1 < reals.size(); r += 2) {
    Mode m;
    const std::complex<double> l0 = out.eigenvalues(reals[r]);
    const bool rigid = std::abs(l0) <= out.zero_tolerance;
    m.kind = rigid ? ModeKind::kRigidBody : ModeKind::kReal;
    m.eigenvalue = l0;
    m.omega_rad_s = 0.0;
    m.natural_frequency_rad_s = rigid ? 0.0 : std::abs(l0);
    m.damping_ratio = rigid ? 0.0 : 1.0;
    m.index = reals[r];
    m.partner_index = reals[r + 1];
    m.shape = UnitPeak(out.right.col(reals[r]).head(n));
    out.modes.push_back(m);
  }
  std::stable_sort(out.modes.begin(), out.modes.end(), [](const Mode& x, const Mode& y) {
    return x.omega_rad_s < y.omega_rad_s;
  });
  return out;
}

}  // namespace

ModalAnalysis AnalyzeModes(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                           const EigenAnalysisOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const Eigen::Index n2 = a.rows();
  if (n2 < 1 || a.cols() != n2 || b.rows() != n2 || b.cols() != n2) {
    throw std::invalid_argument("AnalyzeModes: A and B must be square and of equal size");
  }
  if (n2 == 8) return AnalyzeModesAtSize<8>(a, b, options);
  return AnalyzeModesAtSize<Eigen::Dynamic>(a, b, options);
}

std::vector<int> OscillatoryByFrequency(const ModalAnalysis& a) {
  std::vector<int> idx;
  for (Eigen::Index k = 0; k < a.eigenvalues.size(); ++k) {
    if (a.eigenvalues(k).imag() > a.zero_tolerance) idx.push_back(static_cast<int>(k));
  }
  std::stable_sort(idx.begin(), idx.end(),
                   [&](int i, int j) { return a.eigenvalues(i).imag() < a.eigenvalues(j).imag(); });
  return idx;
}

}  // namespace antenna
