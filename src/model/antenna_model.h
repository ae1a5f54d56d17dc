#ifndef ANTENNA_MODEL_ANTENNA_MODEL_H_
#define ANTENNA_MODEL_ANTENNA_MODEL_H_

// The 4-degree-of-freedom Lagrangian model of the astro-mast antenna system
// (report sections 3.2-3.3): the one model object shared by the simulator, the
// linearization and the gain designers.
//
// Generalized coordinates q = (th1, th2, th3, th4) [rad]:
//   th1, th2  absolute angles of the mast links 1 and 2,
//   th3       gimbal angle relative to link 2 (large: the pitch angle),
//   th4       antenna bending angle relative to the boom.
// Energies: T(q, q') = 1/2 q'^T M(q) q'; V(q) = 1/2 sum_s lambda_s (d_s^T q - r_s)^2
// over the torsion springs; Rayleigh dissipation F = 1/2 D th3'^2 (4.8);
// gimbal motor torque u enters as Q = b u, b = d(relative angle)/dq.

#include <Eigen/Core>

#include "model/kinetic_energy_coefficients.h"
#include "model/parameters.h"

namespace antenna {

template <typename S>
using Vector4T = Eigen::Matrix<S, 4, 1>;
template <typename S>
using Matrix4T = Eigen::Matrix<S, 4, 4>;
template <typename S>
using Vector2T = Eigen::Matrix<S, 2, 1>;

/// Lengths [m] of the consistent model's velocity expressions. Templated so
/// that the mast identification can differentiate through L1 = R L/(R+1).
template <typename S>
struct ModelGeometry {
  S link1_length_m{0.0};     ///< L1
  S link2_length_m{0.0};     ///< L2
  S tip_offset_m{0.0};       ///< L0
  S boom_length_m{0.0};      ///< L23
  S dish_arm_length_m{0.0};  ///< Ls1

  template <typename T>
  ModelGeometry<T> Cast() const {
    return {T(link1_length_m), T(link2_length_m), T(tip_offset_m),
            T(boom_length_m), T(dish_arm_length_m)};
  }
};

/// Velocities (2-vectors in the plane of Fig. 3.3, x horizontal) of every mass
/// of the consistent model. The links are uniform, so their velocity field is
/// linear along the link: v(z) = start + z * per_length, 0 <= z <= length.
template <typename S>
struct BodyVelocities {
  Vector2T<S> link1_start, link1_per_length;  ///< (2.14): v(z) = th1' z
  Vector2T<S> link2_start, link2_per_length;  ///< (2.16): v(z) = th1' L1 + th2' z
  Vector2T<S> gimbal_mass;  ///< M0 on L0 normal to link 2, (2.22)
  Vector2T<S> boom_mass;    ///< M3, (3.2.a)
  Vector2T<S> dish_mass;    ///< M4, (3.4.a)
};

/// The velocity expressions of the report, written as vectors. With
/// V2 = th1' L1 + th2' L2 the horizontal gimbal velocity (3.5),
/// Phi = th2 + th3, Psi = Phi + th4 and e(x) = (sin x, cos x):
///   v_M0 = (V2, L0 th2')                      |v|^2 = (2.22)
///   v_M3 = (V2, 0) + Phi' L23 e(Phi)          |v|^2 = (3.2.a)
///   v_M4 = (V2, 0) + (Phi' L23 + Psi' Ls1) e(Psi)   |v|^2 = (3.4.a)
/// (3.4.a) gives the boom and dish-arm velocities the one direction e(Psi);
/// the model keeps that, as the report's kinetic energy does.
template <typename S>
BodyVelocities<S> ConsistentVelocities(const ModelGeometry<S>& g,
                                       const Vector4T<S>& q,
                                       const Vector4T<S>& qd) {
  using std::cos;
  using std::sin;
  const S phi = q(1) + q(2), psi = q(1) + q(2) + q(3);
  const S phid = qd(1) + qd(2), psid = qd(1) + qd(2) + qd(3);
  const S v2 = qd(0) * g.link1_length_m + qd(1) * g.link2_length_m;
  const S zero(0.0);
  BodyVelocities<S> v;
  v.link1_start << zero, zero;
  v.link1_per_length << qd(0), zero;
  v.link2_start << qd(0) * g.link1_length_m, zero;
  v.link2_per_length << qd(1), zero;
  v.gimbal_mass << v2, g.tip_offset_m * qd(1);
  const S w3 = phid * g.boom_length_m;
  v.boom_mass << v2 + w3 * sin(phi), w3 * cos(phi);
  const S w4 = phid * g.boom_length_m + psid * g.dish_arm_length_m;
  v.dish_mass << v2 + w4 * sin(psi), w4 * cos(psi);
  return v;
}

/// The model: a const object, cheap to copy, safe to share between threads.
class AntennaModel {
 public:
  /// Throws std::invalid_argument if `parameters` fail IsValid.
  AntennaModel(const SystemParameters& parameters, ModelVariant variant);

  ModelVariant variant() const { return variant_; }
  const SystemParameters& parameters() const { return parameters_; }
  /// L1, L2 [m] as the variant uses them.
  double link1_length_m() const { return geometry_.link1_length_m; }
  double link2_length_m() const { return geometry_.link2_length_m; }
  /// m L^3 [kg m^2], the report's normalisation of energies and gains.
  double normalization_kgm2() const { return normalization_kgm2_; }
  /// The coefficient set of the report-1992 variant (empty otherwise).
  const KineticEnergyCoefficients& listing_coefficients() const {
    return listing_;
  }

  /// M(q) = d^2 T / dq'^2 [kg m^2], 4x4 symmetric positive definite.
  /// report-1992: the coefficient form (3.34) with the listing's constants.
  /// consistent: sum over the bodies of m_b J_b^T J_b with J_b = dv_b/dq'
  /// (distributed links integrated exactly along their length). The
  /// velocities are linear in q', so J_b's columns are the velocities at unit
  /// rates: exact, and differentiable in q for any scalar type S (Jets).
  template <typename S>
  Matrix4T<S> MassMatrix(const Vector4T<S>& q) const;

  /// T = 1/2 q'^T M(q) q' [J].
  double KineticEnergy(const Eigen::Vector4d& q, const Eigen::Vector4d& qd) const;

  /// V(q) [J]; the gimbal spring lambda3 acts on th3 - gimbal_rest_rad.
  double PotentialEnergy(const Eigen::Vector4d& q, double gimbal_rest_rad) const;

  /// dV/dq [Nm] = K (q - q_rest), q_rest = (0, 0, gimbal_rest_rad, 0) (3.29).
  Eigen::Vector4d PotentialGradient(const Eigen::Vector4d& q, double gimbal_rest_rad) const;

  /// Inertia of the rigid antenna about the gimbal [kg m^2]:
  /// I_A = L23^2 M3 + (L23 + Ls1)^2 M4 (section 3.5).
  double RigidAntennaInertia() const;

  /// K = d^2 V / dq^2 [Nm/rad] (4.16) = sum_s lambda_s d_s d_s^T.
  Eigen::Matrix4d StiffnessMatrix() const;

  /// C = d^2 F / dq'^2 [Nm s/rad] (4.17): the damper D on th3'.
  Eigen::Matrix4d DampingMatrix() const;

  /// b with Q = b u for a gimbal torque u [Nm]: the derivative of the angle the
  /// motor turns through. consistent: th3 is relative, b = (0, 0, 1, 0);
  /// report-1992: (3.21), b = (0, -1, +1, 0) (design/errata.md).
  Eigen::Vector4d MotorInputVector() const;

 private:
  SystemParameters parameters_;
  ModelVariant variant_;
  ModelGeometry<double> geometry_;
  double normalization_kgm2_;
  KineticEnergyCoefficients listing_;
  Eigen::Matrix4d stiffness_;  ///< K, fixed by the parameters
  Eigen::Matrix4d damping_;    ///< C, fixed by the parameters
};

// ---------------------------------------------------------------------------

namespace internal {

// m * integral_0^len (a + z b)(a + z b)^T dz for the Jacobian rows a, b (2x4).
template <typename S>
Matrix4T<S> DistributedMass(double mass_per_length, const S& len,
                            const Eigen::Matrix<S, 2, 4>& a,
                            const Eigen::Matrix<S, 2, 4>& b) {
  const Matrix4T<S> ab = a.transpose() * b;
  const Matrix4T<S> aa = a.transpose() * a, bb = b.transpose() * b;
  const S half_len2 = 0.5 * len * len, third_len3 = len * len * len / 3.0;
  return mass_per_length * (len * aa + half_len2 * (ab + ab.transpose()) + third_len3 * bb);
}

}  // namespace internal

/// The mast's share of M(q) [kg m^2]: links 1 and 2 (uniform, m per length)
/// and the gimbal mass M0, from their velocities (2.14), (2.16), (2.22). It
/// does not depend on q; it is the whole mass matrix of the double-pendulum
/// mast of section 2.3 in its upper-left 2x2 block.
template <typename S>
Matrix4T<S> MastMassMatrix(const ModelGeometry<S>& g, double mass_per_length,
                           double tip_mass) {
  Eigen::Matrix<S, 2, 4> j_l1a, j_l1b, j_l2a, j_l2b, j_m0;
  for (int j = 0; j < 4; ++j) {
    const BodyVelocities<S> v =
        ConsistentVelocities(g, Vector4T<S>::Zero().eval(), Vector4T<S>::Unit(j).eval());
    j_l1a.col(j) = v.link1_start;
    j_l1b.col(j) = v.link1_per_length;
    j_l2a.col(j) = v.link2_start;
    j_l2b.col(j) = v.link2_per_length;
    j_m0.col(j) = v.gimbal_mass;
  }
  return internal::DistributedMass(mass_per_length, g.link1_length_m, j_l1a, j_l1b) +
         internal::DistributedMass(mass_per_length, g.link2_length_m, j_l2a, j_l2b) +
         tip_mass * j_m0.transpose() * j_m0;
}

/// K = sum_s lambda_s d_s d_s^T [Nm/rad] of the torsion springs (3.18), (4.7):
/// lambda1 on th1, lambda2 on th2 - th1, lambda3 on th3, lambda4 on th4.
template <typename S>
Matrix4T<S> SpringStiffness(const S& lambda1, const S& lambda2, const S& lambda3,
                            const S& lambda4) {
  Matrix4T<S> k = Matrix4T<S>::Zero();
  const Vector4T<S> d1(S(1), S(0), S(0), S(0)), d2(S(-1), S(1), S(0), S(0)),
      d3(S(0), S(0), S(1), S(0)), d4(S(0), S(0), S(0), S(1));
  k += lambda1 * d1 * d1.transpose();
  k += lambda2 * d2 * d2.transpose();
  k += lambda3 * d3 * d3.transpose();
  k += lambda4 * d4 * d4.transpose();
  return k;
}

/// The antenna's share of M(q) [kg m^2]: the boom mass M3 and the dish mass
/// M4 from their velocities (3.2.a), (3.4.a). It depends on q through the
/// pitch Phi = th2 + th3 and Psi = Phi + th4. With the geometry L1 = 1,
/// L2 = 0 the first two coordinates become the mast-top lateral
/// displacement and slope: the finite-element model (fe/fe_system.h)
/// attaches the antenna to its top node with this same function.
///
/// `base` is added first, (base + M3 part) + M4 part: the consistent model's
/// M(q) is MastMassMatrix + this in exactly the summation order its golden
/// designs were computed with (the max_decay optimum moves with the last bit
/// of M; tests/golden/).
template <typename S>
Matrix4T<S> AntennaMassMatrix(const ModelGeometry<S>& g, const AntennaParameters& antenna,
                              const Vector4T<S>& q, const Matrix4T<S>& base = Matrix4T<S>::Zero()) {
  // Jacobians dv/dq' of the antenna masses, column j = velocity at q' = e_j.
  Eigen::Matrix<S, 2, 4> j_m3, j_m4;
  for (int j = 0; j < 4; ++j) {
    const BodyVelocities<S> v = ConsistentVelocities(g, q, Vector4T<S>::Unit(j).eval());
    j_m3.col(j) = v.boom_mass;
    j_m4.col(j) = v.dish_mass;
  }
  return base + antenna.boom_mass_kg * j_m3.transpose() * j_m3 + antenna.dish_mass_kg * j_m4.transpose() * j_m4;
}

template <typename S>
Matrix4T<S> AntennaModel::MassMatrix(const Vector4T<S>& q) const {
  if (variant_ == ModelVariant::kReport1992) {
    return MassMatrixFromCoefficients(listing_, q);
  }
  const ModelGeometry<S> g = geometry_.template Cast<S>();
  return AntennaMassMatrix(g, parameters_.antenna, q,
                           MastMassMatrix(g, parameters_.mast.mass_per_length_kg_per_m, parameters_.mast.tip_mass_kg));
}

}  // namespace antenna

#endif  // ANTENNA_MODEL_ANTENNA_MODEL_H_
