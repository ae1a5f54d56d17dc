#include "dynamics/lagrange.h"

#include <ceres/jet.h>

#include <Eigen/Cholesky>
#include <stdexcept>

namespace antenna {

LagrangeTerms LagrangeTermsFromDerivatives(const Eigen::Matrix4d& mass,
                                           const std::array<Eigen::Matrix4d, 4>& dm,
                                           const Eigen::Vector4d& qd) {
  // M' = sum_k dM/dq_k q'_k; (dT/dq)_k = 1/2 q'^T dM/dq_k q'.
  LagrangeTerms out;
  out.mass = mass;
  Eigen::Matrix4d mdot = Eigen::Matrix4d::Zero();
  Eigen::Vector4d dtdq;
  for (int k = 0; k < 4; ++k) {
    mdot += dm[k] * qd(k);
    dtdq(k) = 0.5 * qd.dot(dm[k] * qd);
  }
  out.velocity_terms = mdot * qd - dtdq;
  return out;
}

LagrangeTerms EvaluateLagrangeTerms(const AntennaModel& model, const Eigen::Vector4d& q,
                                    const Eigen::Vector4d& qd) {
  using Jet = ceres::Jet<double, 4>;
  Vector4T<Jet> qj;
  for (int k = 0; k < 4; ++k) qj(k) = Jet(q(k), k);
  const Matrix4T<Jet> mj = model.MassMatrix(qj);
  // M = the Jets' values; dM/dq_k their derivative parts.
  Eigen::Matrix4d mass;
  std::array<Eigen::Matrix4d, 4> dm;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      mass(i, j) = mj(i, j).a;
      for (int k = 0; k < 4; ++k) dm[k](i, j) = mj(i, j).v[k];
    }
  }
  return LagrangeTermsFromDerivatives(mass, dm, qd);
}

Eigen::Vector4d Accelerations(const AntennaModel& model, const Eigen::Vector4d& q,
                              const Eigen::Vector4d& qd, double torque_Nm,
                              double gimbal_rest_rad) {
  const LagrangeTerms terms = EvaluateLagrangeTerms(model, q, qd);
  const Eigen::Vector4d rhs = model.MotorInputVector() * torque_Nm - terms.velocity_terms -
                              model.PotentialGradient(q, gimbal_rest_rad) -
                              model.DampingMatrix() * qd;
  const Eigen::LLT<Eigen::Matrix4d> llt(terms.mass);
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
