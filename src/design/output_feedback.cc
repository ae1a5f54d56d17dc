#include "design/output_feedback.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

namespace antenna {

bool OutputFeedbackLoop::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  const Eigen::Index n = a0.rows();
  if (n < 1 || a0.cols() != n || e.rows() != n || e.cols() != n || b.size() != n || m.cols() != n) {
    return fail("loop: E and A0 must be N x N, b of size N and M of N columns (N >= 1)");
  }
  if (m.rows() < 1 || m.rows() > kMaxLoopParameters) {
    return fail("loop: 1 to " + std::to_string(kMaxLoopParameters) + " parameters (rows of M), got " +
                std::to_string(m.rows()));
  }
  if (static_cast<Eigen::Index>(states.size()) != n) return fail("loop: one name per state");
  if (!e.allFinite() || !a0.allFinite() || !b.allFinite() || !m.allFinite()) {
    return fail("loop: every entry must be finite");
  }
  if (!(scale > 0.0) || !std::isfinite(scale)) return fail("loop: the gain normalisation s must be finite and above 0");
  return true;
}

Eigen::MatrixXd OutputFeedbackLoop::ClosedLoopB(const Eigen::VectorXd& p) const {
  if (p.size() != num_parameters()) {
    throw std::invalid_argument("loop: " + std::to_string(num_parameters()) + " parameters, got " +
                                std::to_string(p.size()));
  }
  return a0 - (scale * b) * (p.transpose() * m);
}

Eigen::MatrixXd OutputFeedbackLoop::ClosedLoopMatrix(const Eigen::VectorXd& p) const {
  return e.partialPivLu().solve(ClosedLoopB(p));
}

Eigen::VectorXd OutputFeedbackLoop::InputResponse() const { return e.partialPivLu().solve(b); }

Eigen::RowVectorXd OutputFeedbackLoop::MeasuredGains(const Eigen::VectorXd& p) const {
  if (p.size() != num_parameters()) {
    throw std::invalid_argument("loop: " + std::to_string(num_parameters()) + " parameters, got " +
                                std::to_string(p.size()));
  }
  return p.transpose() * m;
}

LoopEigen LoopEigenSensitivities(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p) {
  std::string error;
  if (!loop.IsValid(&error)) throw std::invalid_argument(error);
  LoopEigen out;
  out.analysis = AnalyzeModes(loop.e, loop.ClosedLoopB(p));
  const Eigen::Index n = out.analysis.eigenvalues.size();
  out.gradients.resize(n, loop.num_parameters());
  const Eigen::VectorXcd b = loop.b.cast<std::complex<double>>();
  const Eigen::MatrixXcd m = loop.m.cast<std::complex<double>>();
  for (Eigen::Index k = 0; k < n; ++k) {
    // psi_k^T b (plain transpose, no conjugation: 5.29).
    const std::complex<double> psi_b = (out.analysis.left.col(k).transpose() * b)(0);
    out.gradients.row(k) = -loop.scale * psi_b * (m * out.analysis.right.col(k)).transpose();
  }
  return out;
}

}  // namespace antenna
