#include "design/closed_loop_response.h"

#include <array>

#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

namespace antenna {

TorqueSamples ClosedLoopTorque(const DesignPlant& plant, const Vector8d& g, const Vector8d& z0,
                               double horizon, int samples, bool with_gradient) {
  TorqueSamples out;
  const double n = plant.normalization_kgm2;
  const double h = horizon / (samples - 1);
  const Matrix8d a_cl = plant.ClosedLoopMatrix(g);
  const Matrix8d phi = (a_cl * h).exp();
  const Vector8d d = plant.A().partialPivLu().solve(plant.InputColumn());
  std::array<Matrix8d, 8> dphi;
  if (with_gradient) {
    for (int l = 0; l < 8; ++l) {
      Eigen::Matrix<double, 16, 16> block = Eigen::Matrix<double, 16, 16>::Zero();
      block.topLeftCorner<8, 8>() = a_cl;
      block.bottomRightCorner<8, 8>() = a_cl;
      block.topRightCorner<8, 8>().col(l) = -n * d;  // E_l = -N d e_l^T
      dphi[l] = (block * h).exp().topRightCorner<8, 8>();
    }
  }
  Vector8d z = z0;
  Matrix8d dz = Matrix8d::Zero();  // column l: dz/dg_l
  for (int i = 0; i < samples; ++i) {
    out.t.push_back(h * i);
    out.torque_Nm.push_back(-n * g.dot(z));
    if (with_gradient) out.gradient.push_back(-n * z.transpose() - n * g.transpose() * dz);
    if (i + 1 == samples) break;
    if (with_gradient) {
      Matrix8d next = phi * dz;
      for (int l = 0; l < 8; ++l) next.col(l) += dphi[l] * z;
      dz = next;
    }
    z = phi * z;
  }
  return out;
}

}  // namespace antenna
