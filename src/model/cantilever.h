#ifndef ANTENNA_MODEL_CANTILEVER_H_
#define ANTENNA_MODEL_CANTILEVER_H_

// Uniform Euler-Bernoulli cantilever with a lumped mass and rotary inertia at
// its free end (report section 2.2, appendix A): the idealised astro-mast.

#include <vector>

#include "model/parameters.h"

namespace antenna {

/// Mass and rotary inertia carried at the free end.
struct TipLoad {
  double mass_kg = 0.0;
  double inertia_kgm2 = 0.0;
};

/// A clamped-free uniform beam carrying a TipLoad.
struct CantileverBeam {
  double length_m = 0.0;
  double bending_stiffness_Nm2 = 0.0;     ///< EI.
  double mass_per_length_kg_per_m = 0.0;  ///< m.
  TipLoad tip;
};

/// Frequency function of the beam at circular frequency omega.
///
/// With a^4 = omega^2 m / EI (2.8a) and the clamped mode shape (2.9)
///   Phi(x) = sin(ax) - sinh(ax) + k [cos(ax) - cosh(ax)],
/// the free-end conditions are
///   EI Phi''(L)  = J omega^2 Phi'(L)    (moment balances the rotary inertia)
///   EI Phi'''(L) = -M omega^2 Phi(L)    (shear balances the tip mass).
/// They are linear in (1, k); this returns the determinant of that 2x2
/// system divided by -2 EI^2 a^5, which is 1 + cos(aL) cosh(aL) for a bare
/// beam. Its zeros are the natural frequencies. (The report's closed form
/// (2.8) is an independent route to the same function; see the tests.)
double FrequencyFunction(const CantileverBeam& beam, double omega_rad_s);

/// The first `count` natural frequencies [rad/s], ascending, as the zeros of
/// FrequencyFunction (bracketed on a grid of aL, refined by TOMS 748).
std::vector<double> NaturalFrequencies(const CantileverBeam& beam, int count);

/// The constant k of the mode shape (2.9) at a natural frequency, from the
/// moment condition at the free end (2.9a).
double ModeShapeConstant(const CantileverBeam& beam, double omega_rad_s);

/// Mode shape (2.9) with A = 1 at position x_m (0 <= x <= L).
double ModeShape(const CantileverBeam& beam, double omega_rad_s, double x_m);

/// The first zero of the mode shape inside (0, L], as x/L: the crossover
/// point K of section 2.2 (for the second mode). Returns a negative value if
/// the shape does not cross zero (the first mode).
double CrossoverPoint(const CantileverBeam& beam, double omega_rad_s);

/// The idealised astro-mast of section 2.2 derived from the NASA data.
struct MastIdealization {
  double tip_mass_kg = 0.0;             ///< M0 = m3 + m4 (2.1).
  double tip_inertia_kgm2 = 0.0;        ///< Ip = I3 + I4 + m4 (b^2 - a^2) (2.4).
  double tip_offset_m = 0.0;            ///< L0 = sqrt(Ip / M0) (2.5).
  double mass_per_length_mode1 = 0.0;   ///< m1 [kg/m], fitted to the bare omega1.
  double mass_per_length_mode2 = 0.0;   ///< m2 [kg/m], fitted to the bare omega2.
  double mass_per_length_mean = 0.0;    ///< m = (m1 + m2)/2 (2.12).
};

/// Derives the idealisation. m_i = (a_i L)^4 EI / (omega_i^2 L^4) (2.7 with
/// the exponent 4; the report prints 8, see design/errata.md), where a_i L are
/// the bare cantilever's roots (1.875, 4.694), computed, not typed.
MastIdealization IdealizeMast(const MastDataParameters& data);

/// One row of the table of section 2.2.
struct TipCase {
  TipLoad tip;
  double omega1_rad_s = 0.0;  ///< First mode, beam with m1.
  double omega2_rad_s = 0.0;  ///< Second mode, beam with m2.
};

/// The four tip cases of section 2.2: bare, mass only, inertia only, both.
/// Mode 1 uses m1 and mode 2 uses m2, as the report does.
std::vector<TipCase> TipCases(const MastDataParameters& data,
                              const MastIdealization& mast);

/// K of section 2.2 as x/L: the crossover of the second mode of the
/// idealised mast (m2, with M0 and Ip at the tip); where appendix C puts its
/// second accelerometer (0.902873 with the report's data).
double IdealizedMastCrossover(const MastDataParameters& data);

}  // namespace antenna

#endif  // ANTENNA_MODEL_CANTILEVER_H_
