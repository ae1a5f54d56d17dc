#include "design/closed_loop.h"

#include "design/controller.h"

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

OutputFeedbackLoop DesignPlant::StateFeedbackLoop() const {
  OutputFeedbackLoop loop;
  loop.e = A();
  loop.a0 = system.FirstOrderB();
  loop.b = InputColumn();
  loop.m = Eigen::MatrixXd::Identity(8, 8);
  loop.scale = normalization_kgm2;
  loop.states = DesignStateNames();
  return loop;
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

}  // namespace antenna
