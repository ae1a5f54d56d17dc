#include "dynamics/lagrange.h"

#include <ceres/jet.h>

#include <Eigen/Cholesky>
#include <stdexcept>

namespace antenna {

Eigen::Vector4d VelocityTerms(const AntennaModel& model, const Eigen::Vector4d& q,
                              const Eigen::Vector4d& qd) {
  using Jet = ceres::Jet<double, 4>;
  Vector4T<Jet> qj;
  for (int k = 0; k < 4; ++k) qj(k) = Jet(q(k), k);
  const Matrix4T<Jet> mj = model.MassMatrix(qj);
  // dM/dq_k and M' = sum_k dM/dq_k q'_k.
  Eigen::Matrix4d mdot = Eigen::Matrix4d::Zero();
  Eigen::Vector4d dtdq;
  for (int k = 0; k < 4; ++k) {
    Eigen::Matrix4d dm;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) dm(i, j) = mj(i, j).v[k];
    mdot += dm * qd(k);
    dtdq(k) = 0.5 * qd.dot(dm * qd);
  }
  return mdot * qd - dtdq;
}

Eigen::Vector4d Accelerations(const AntennaModel& model, const Eigen::Vector4d& q,
                              const Eigen::Vector4d& qd, double torque_Nm,
                              double gimbal_rest_rad) {
  const Eigen::Vector4d rhs = model.MotorInputVector() * torque_Nm - VelocityTerms(model, q, qd) -
                              model.PotentialGradient(q, gimbal_rest_rad) -
                              model.DampingMatrix() * qd;
  const Eigen::LLT<Eigen::Matrix4d> llt(model.MassMatrix(q));
  if (llt.info() != Eigen::Success) {
    throw std::runtime_error("the mass matrix is not positive definite along the trajectory");
  }
  return llt.solve(rhs);
}

double MechanicalEnergy(const AntennaModel& model, const Eigen::Vector4d& q,
                        const Eigen::Vector4d& qd, double gimbal_rest_rad) {
  return model.KineticEnergy(q, qd) + model.PotentialEnergy(q, gimbal_rest_rad);
}

}  // namespace antenna
