#include "linear/linearization.h"

#include <Eigen/Cholesky>
#include <stdexcept>
#include <string>

namespace antenna {

LinearizedSystem Linearize(const AntennaModel& model, double pitch_angle_rad) {
  LinearizedSystem lin;
  lin.pitch_angle_rad = pitch_angle_rad;
  const Eigen::Vector4d q0(0.0, 0.0, pitch_angle_rad, 0.0);
  lin.mass = model.MassMatrix(q0);
  lin.damping = model.DampingMatrix();
  lin.stiffness = model.StiffnessMatrix();
  lin.input = model.MotorInputVector();
  Eigen::LLT<Eigen::Matrix4d> llt(lin.mass);
  if (llt.info() != Eigen::Success) {
    throw std::invalid_argument(
        "mass matrix is not positive definite at the pitch angle " +
        std::to_string(pitch_angle_rad) + " rad");
  }
  return lin;
}

Eigen::Matrix<double, 8, 8> LinearizedSystem::FirstOrderA() const {
  Eigen::Matrix<double, 8, 8> a = Eigen::Matrix<double, 8, 8>::Zero();
  a.topLeftCorner<4, 4>() = mass;
  a.bottomRightCorner<4, 4>() = mass;
  return a;
}

Eigen::Matrix<double, 8, 8> LinearizedSystem::FirstOrderB() const {
  Eigen::Matrix<double, 8, 8> b = Eigen::Matrix<double, 8, 8>::Zero();
  b.topRightCorner<4, 4>() = mass;
  b.bottomLeftCorner<4, 4>() = -stiffness;
  b.bottomRightCorner<4, 4>() = -damping;
  return b;
}

Eigen::Matrix<double, 8, 1> LinearizedSystem::FirstOrderInput() const {
  Eigen::Matrix<double, 8, 1> u = Eigen::Matrix<double, 8, 1>::Zero();
  u.tail<4>() = input;
  return u;
}

}  // namespace antenna
