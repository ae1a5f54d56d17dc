#ifndef ANTENNA_MODEL_KINETIC_ENERGY_COEFFICIENTS_H_
#define ANTENNA_MODEL_KINETIC_ENERGY_COEFFICIENTS_H_

// The coefficient form of the kinetic energy, (3.14)-(3.15):
//
//   T / (m L^3) = C1 th1'^2 + (C2 + C3 sin(Phi) + C4 sin(Psi)) th2'^2
//               + C5 th3'^2 + C6 th4'^2
//               + (C7 + C8 sin(Phi) + C9 sin(Psi)) th1' th2'
//               + (C10 sin(Phi) + C11 sin(Psi)) th1' th3' + C12 sin(Psi) th1' th4'
//               + (C13 + C14 sin(Phi) + C15 sin(Psi)) th2' th3'
//               + (C16 + C17 sin(Psi)) th2' th4' + C18 th3' th4',
//   Phi = th2 + th3,  Psi = th2 + th3 + th4.
//
// This is the one place where the report's coefficients are transcribed: the
// report-1992 variant must reproduce the listings, slips included. The
// consistent variant does not use this form; it derives M(q) from the
// velocities (antenna_model.h). CorrectedCoefficients exists so that a test
// can check the coefficient form against that derivation.

#include <array>

#include <Eigen/Core>

#include "model/parameters.h"

namespace antenna {

/// C1..C18 of (3.15); c[k] is C_k, c[0] is unused. Dimensionless (T / mL^3).
struct KineticEnergyCoefficients {
  std::array<double, 19> c{};
  /// m L^3 [kg m^2], the normalisation of (3.14) and (3.16).
  double normalization_kgm2 = 0.0;
};

/// L1 and L2 [m] of the report-1992 variant: the listings' 46.575 and 14.118
/// unless the problem file overrides them.
double ListingLink1Length(const MastParameters& mast);
double ListingLink2Length(const MastParameters& mast);

/// The constants block of the listings (FACT in IVP, CONSTANTS in IVPC,
/// EIGEN, EIGOP) with its three slips (design/errata.md):
///   - C2's mast part is the printed B of (2.27.2);
///   - C7 uses the variable R, never set, hence zero: only the M3, M4 terms;
///   - C13's M3 part is M3 L23 instead of M3 L23^2;
/// and the listing's L1, L2 (not R L/(R+1), L/(R+1)).
KineticEnergyCoefficients ListingCoefficients(const SystemParameters& p);

/// (3.15) with the three slips corrected and L1 = R L/(R+1), L2 = L/(R+1):
/// the coefficients that follow from the velocities (2.15)-(2.23), (3.2.a),
/// (3.4.a). For tests and documentation.
KineticEnergyCoefficients CorrectedCoefficients(const SystemParameters& p);

/// The mass matrix (3.34) [kg m^2] of the coefficient form at q (4x1, rad):
/// M = m L^3 * [[2C1, C7+C8 sPhi+C9 sPsi, C10 sPhi+C11 sPsi, C12 sPsi], ...].
template <typename S>
Eigen::Matrix<S, 4, 4> MassMatrixFromCoefficients(
    const KineticEnergyCoefficients& k, const Eigen::Matrix<S, 4, 1>& q) {
  using std::sin;
  const auto& c = k.c;
  const S sphi = sin(q(1) + q(2));
  const S spsi = sin(q(1) + q(2) + q(3));
  Eigen::Matrix<S, 4, 4> m;
  m(0, 0) = S(2.0 * c[1]);
  m(0, 1) = c[7] + c[8] * sphi + c[9] * spsi;
  m(0, 2) = c[10] * sphi + c[11] * spsi;
  m(0, 3) = c[12] * spsi;
  m(1, 1) = 2.0 * (c[2] + c[3] * sphi + c[4] * spsi);
  m(1, 2) = c[13] + c[14] * sphi + c[15] * spsi;
  m(1, 3) = c[16] + c[17] * spsi;
  m(2, 2) = S(2.0 * c[5]);
  m(2, 3) = S(c[18]);
  m(3, 3) = S(2.0 * c[6]);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < i; ++j) m(i, j) = m(j, i);
  return m * k.normalization_kgm2;
}

}  // namespace antenna

#endif  // ANTENNA_MODEL_KINETIC_ENERGY_COEFFICIENTS_H_
