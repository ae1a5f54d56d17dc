#ifndef ANTENNA_DYNAMICS_MASS_MATRIX_SERIES_H_
#define ANTENNA_DYNAMICS_MASS_MATRIX_SERIES_H_

// M(q) as data over a trigonometric basis, differentiated by the code: the
// simulator's fast path (design/performance.md, "The right-hand side").
//
// Both variants' M(q) depend on q only through the pitch angles
// Phi = th2 + th3 and Psi = th2 + th3 + th4 (antenna_model.h; (3.15)), and
// are trigonometric polynomials in them. The series
//
//   M(q) = A_0 + sum_t A_t f_t(a_t . q),   f_t = sin or cos,
//
// with integer frequency vectors a_t over the candidate angles
// {Phi, Psi, Psi - Phi, 2 Phi, 2 Psi, Phi + Psi}, is obtained from the
// model's own AntennaModel::MassMatrix by least squares on a grid of pitch
// angles; terms whose coefficient matrix is rounding are dropped. Its
// derivatives are exact: dM/dq_k = sum_t A_t f_t'(a_t . q) a_tk. Nothing of
// the model is typed here; the construction checks the series against
// MassMatrix at off-grid points in all four coordinates and throws if they
// differ by more than rounding (a model that left the basis would fail
// loudly, not silently). The Jet path (dynamics/lagrange.h,
// EvaluateLagrangeTerms) stays the test oracle for the derivatives.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "dynamics/lagrange.h"
#include "model/antenna_model.h"

namespace antenna {

class MassMatrixSeries {
 public:
  struct Term {
    Eigen::Matrix4d coefficient;  ///< A_t [kg m^2]
    Eigen::Vector4d frequency;    ///< a_t (integers), the angle a_t . q
    bool sine = true;             ///< f_t = sin (true) or cos (false)
    std::string angle;            ///< "Phi", "Psi", "Psi-Phi", ... (documentation)
  };

  /// Builds the series of `model`'s M(q). Throws std::runtime_error if M(q)
  /// is not represented to within 1e-13 of |M| (relative, max norm) at the
  /// check points.
  explicit MassMatrixSeries(const AntennaModel& model);

  /// M(q) [kg m^2].
  Eigen::Matrix4d Mass(const Eigen::Vector4d& q) const;

  /// M(q) and h(q, q') = M' q' - dT/dq [Nm] (dynamics/lagrange.h), from the
  /// series' exact derivatives; no allocation, fixed 4x4 types.
  LagrangeTerms Terms(const Eigen::Vector4d& q, const Eigen::Vector4d& qd) const;

  const Eigen::Matrix4d& constant() const { return constant_; }
  const std::vector<Term>& terms() const { return terms_; }
  /// The largest relative difference to MassMatrix seen at the check points.
  double representation_error() const { return representation_error_; }

  /// Relative bound of the construction check (max norm over |M|).
  static constexpr double kRepresentationTolerance = 1e-13;

 private:
  Eigen::Matrix4d constant_;
  std::vector<Term> terms_;
  double representation_error_ = 0.0;
};

/// Solves M x = b for a symmetric 4x4 M (its lower triangle is read) by the
/// closed-form Cholesky factorization M = L L^T; returns false (x untouched)
/// if M is not positive definite. The unrolled form of Eigen's LLT, which it
/// equals to rounding (tests/simulation_test.cc).
bool SolveSymmetricPositiveDefinite4(const Eigen::Matrix4d& m, const Eigen::Vector4d& b,
                                     Eigen::Vector4d* x);

/// q'' [rad/s^2] as dynamics/lagrange.h's Accelerations, with M and h from
/// the series and the model's K, C and b. Throws std::runtime_error if M(q)
/// is not positive definite.
Eigen::Vector4d SeriesAccelerations(const AntennaModel& model, const MassMatrixSeries& series,
                                    const Eigen::Vector4d& q, const Eigen::Vector4d& qd,
                                    double torque_Nm, double gimbal_rest_rad);

}  // namespace antenna

#endif  // ANTENNA_DYNAMICS_MASS_MATRIX_SERIES_H_
