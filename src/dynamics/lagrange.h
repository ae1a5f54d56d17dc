#ifndef ANTENNA_DYNAMICS_LAGRANGE_H_
#define ANTENNA_DYNAMICS_LAGRANGE_H_

// The nonlinear equations of motion from the model's T, V, F and Q
// (Lagrange's equations, section 3.3):
//
//   d/dt(dT/dq') - dT/dq + dV/dq + dF/dq' = Q
//   <=>  M(q) q'' = b u - h(q, q') - dV/dq - C q',
//        h(q, q') = M'(q, q') q' - dT/dq,  with
//        M' q' = sum_k (dM/dq_k) q'_k q',  (dT/dq)_k = 1/2 q'^T (dM/dq_k) q'.
//
// dM/dq_k comes from forward-mode automatic differentiation (Ceres Jets) of
// the same AntennaModel::MassMatrix every other part of the toolkit uses; no
// term of (3.26)-(3.35) is typed.

#include <array>

#include <Eigen/Core>

#include "model/antenna_model.h"

namespace antenna {

/// M(q) and h(q, q') from one forward-mode pass over q.
struct LagrangeTerms {
  Eigen::Matrix4d mass;             ///< M(q) [kg m^2]
  Eigen::Vector4d velocity_terms;   ///< h(q, q') [Nm]
};
LagrangeTerms EvaluateLagrangeTerms(const AntennaModel& model, const Eigen::Vector4d& q,
                                    const Eigen::Vector4d& qd);

/// The same terms from M(q) and its derivatives dM/dq_k at q (any 4x4 mass
/// matrix: the finite-element slew, fe/fe_maneuver.h, uses the antenna's).
LagrangeTerms LagrangeTermsFromDerivatives(const Eigen::Matrix4d& mass,
                                           const std::array<Eigen::Matrix4d, 4>& mass_derivatives,
                                           const Eigen::Vector4d& qd);

/// q'' [rad/s^2] for the motor torque u [Nm], with the gimbal spring at rest
/// at gimbal_rest_rad. Solves M(q) q'' = ... by Cholesky (no inverse).
/// Throws std::runtime_error if M(q) is not positive definite.
Eigen::Vector4d Accelerations(const AntennaModel& model, const Eigen::Vector4d& q,
                              const Eigen::Vector4d& qd, double torque_Nm,
                              double gimbal_rest_rad);

/// T + V [J] at the state (q, q').
double MechanicalEnergy(const AntennaModel& model, const Eigen::Vector4d& q,
                        const Eigen::Vector4d& qd, double gimbal_rest_rad);

}  // namespace antenna

#endif  // ANTENNA_DYNAMICS_LAGRANGE_H_
