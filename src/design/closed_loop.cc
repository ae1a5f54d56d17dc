#include "design/closed_loop.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <stdexcept>
#include <cmath>

namespace antenna {

Matrix8d DesignPlant::ClosedLoopB(const Vector8d& gains) const {
  return system.FirstOrderB() - normalization_kgm2 * InputColumn() * gains.transpose();
}

Matrix8d DesignPlant::ClosedLoopMatrix(const Vector8d& gains) const {
  return A().partialPivLu().solve(ClosedLoopB(gains));
}

ClosedLoopEigen ClosedLoopEigenSensitivities(const DesignPlant& plant, const Vector8d& gains) {
  ClosedLoopEigen out;
  out.analysis = AnalyzeModes(plant.A(), plant.ClosedLoopB(gains));
  const Eigen::Index n = out.analysis.eigenvalues.size();
  out.gradients.resize(n, 8);
  const Eigen::VectorXcd c = plant.InputColumn().cast<std::complex<double>>();
  for (Eigen::Index k = 0; k < n; ++k) {
    // psi_k^T [0; b] (plain transpose, no conjugation: 5.29).
    const std::complex<double> psi_c = (out.analysis.left.col(k).transpose() * c)(0);
    out.gradients.row(k) =
        -plant.normalization_kgm2 * psi_c * out.analysis.right.col(k).transpose();
  }
  return out;
}

Eigen::Matrix<std::complex<double>, 8, 1> ClosedLoopEigenvalues(const DesignPlant& plant, const Vector8d& gains) {
  const Eigen::EigenSolver<Matrix8d> solver(plant.ClosedLoopMatrix(gains), /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) {
    throw std::runtime_error("ClosedLoopEigenvalues: the eigenvalue iteration did not converge");
  }
  return solver.eigenvalues();
}

Eigen::Matrix<double, 1, 8> OmegaGradient(const Eigen::Matrix<std::complex<double>, 1, 8>& dl) {
  return dl.imag();
}

Eigen::Matrix<double, 1, 8> DampingRatioGradient(
    std::complex<double> lambda, const Eigen::Matrix<std::complex<double>, 1, 8>& dl) {
  const double re = lambda.real(), im = lambda.imag(), r2 = re * re + im * im;
  // (5.58): [Re (Re Re' + Im Im') - Re' (Re^2 + Im^2)] / (Re^2 + Im^2)^(3/2)
  return (re * (re * dl.real() + im * dl.imag()) - dl.real() * r2) / std::pow(r2, 1.5);
}

}  // namespace antenna
