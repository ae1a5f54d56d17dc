#include "model/cantilever.h"

#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace antenna {
namespace {

// a = (omega^2 m / EI)^(1/4), (2.8a).
double WaveNumber(const CantileverBeam& beam, double omega) {
  return std::pow(omega * omega * beam.mass_per_length_kg_per_m /
                      beam.bending_stiffness_Nm2,
                  0.25);
}

// omega for a given dimensionless aL.
double OmegaOf(const CantileverBeam& beam, double aL) {
  const double a = aL / beam.length_m;
  return a * a *
         std::sqrt(beam.bending_stiffness_Nm2 / beam.mass_per_length_kg_per_m);
}

// Bracket-and-refine the zeros of f on [lo, hi] sampled with `step`.
template <typename F>
std::vector<double> Zeros(F f, double lo, double hi, double step, int count) {
  std::vector<double> roots;
  double x0 = lo;
  double f0 = f(x0);
  for (double x1 = lo + step; x1 <= hi && static_cast<int>(roots.size()) < count;
       x1 += step) {
    const double f1 = f(x1);
    if (f0 == 0.0) {
      roots.push_back(x0);
    } else if ((f0 < 0.0) != (f1 < 0.0)) {
      std::uintmax_t max_iter = 200;
      const auto bracket = boost::math::tools::toms748_solve(
          f, x0, x1, f0, f1, boost::math::tools::eps_tolerance<double>(52),
          max_iter);
      roots.push_back(0.5 * (bracket.first + bracket.second));
    }
    x0 = x1;
    f0 = f1;
  }
  return roots;
}

}  // namespace

double FrequencyFunction(const CantileverBeam& beam, double omega) {
  const double EI = beam.bending_stiffness_Nm2;
  const double a = WaveNumber(beam, omega);
  const double aL = a * beam.length_m;
  const double s = std::sin(aL), c = std::cos(aL);
  const double sh = std::sinh(aL), ch = std::cosh(aL);
  const double w2 = omega * omega;
  const double J = beam.tip.inertia_kgm2, M = beam.tip.mass_kg;
  // Rows: moment and shear conditions; columns: coefficients of 1 and k.
  const double m11 = -EI * a * a * (s + sh) - J * w2 * a * (c - ch);
  const double m12 = -EI * a * a * (c + ch) + J * w2 * a * (s + sh);
  const double m21 = -EI * a * a * a * (c + ch) + M * w2 * (s - sh);
  const double m22 = EI * a * a * a * (s - sh) + M * w2 * (c - ch);
  return (m11 * m22 - m12 * m21) / (-2.0 * EI * EI * std::pow(a, 5));
}

std::vector<double> NaturalFrequencies(const CantileverBeam& beam, int count) {
  auto f = [&](double aL) { return FrequencyFunction(beam, OmegaOf(beam, aL)); };
  std::vector<double> aLs = Zeros(f, 1e-3, 40.0, 1e-2, count);
  if (static_cast<int>(aLs.size()) < count) {
    throw std::runtime_error("cantilever: fewer natural frequencies than asked for");
  }
  std::vector<double> omegas;
  for (double aL : aLs) omegas.push_back(OmegaOf(beam, aL));
  return omegas;
}

double ModeShapeConstant(const CantileverBeam& beam, double omega) {
  const double EI = beam.bending_stiffness_Nm2;
  const double a = WaveNumber(beam, omega);
  const double aL = a * beam.length_m;
  const double s = std::sin(aL), c = std::cos(aL);
  const double sh = std::sinh(aL), ch = std::cosh(aL);
  const double J = beam.tip.inertia_kgm2, w2 = omega * omega;
  // (2.9a)
  return (EI * a * (s + sh) + w2 * J * (c - ch)) /
         (w2 * J * (s + sh) - EI * a * (c + ch));
}

double ModeShape(const CantileverBeam& beam, double omega, double x) {
  const double a = WaveNumber(beam, omega);
  const double k = ModeShapeConstant(beam, omega);
  return std::sin(a * x) - std::sinh(a * x) +
         k * (std::cos(a * x) - std::cosh(a * x));
}

double CrossoverPoint(const CantileverBeam& beam, double omega) {
  const double L = beam.length_m;
  auto f = [&](double xi) { return ModeShape(beam, omega, xi * L); };
  // Phi ~ x^2 near the clamp: start the scan away from x = 0.
  std::vector<double> zeros = Zeros(f, 1e-3, 1.0 + 1e-12, 1e-3, 1);
  return zeros.empty() ? -1.0 : zeros.front();
}

MastIdealization IdealizeMast(const MastDataParameters& d) {
  MastIdealization out;
  out.tip_mass_kg = d.offset_structure_mass_kg + d.platform_mass_kg;
  out.tip_inertia_kgm2 =
      d.offset_structure_inertia_kgm2 + d.platform_inertia_kgm2 +
      d.platform_mass_kg * (d.platform_offset_b_m * d.platform_offset_b_m -
                            d.platform_offset_a_m * d.platform_offset_a_m);
  out.tip_offset_m = std::sqrt(out.tip_inertia_kgm2 / out.tip_mass_kg);

  // Bare-beam roots aL: the frequencies of any unit bare beam scale as
  // omega = (aL)^2 sqrt(EI/(m L^4)); with EI = m = L = 1, omega = (aL)^2.
  const CantileverBeam unit{1.0, 1.0, 1.0, {}};
  const std::vector<double> w = NaturalFrequencies(unit, 2);
  const double L4 = std::pow(d.length_m, 4);
  // omega_i^2 = (a_i L)^4 EI / (m L^4)  =>  m_i = (a_i L)^4 EI / (omega_i^2 L^4),
  // and (a_i L)^4 = w_i^2.
  out.mass_per_length_mode1 =
      w[0] * w[0] * d.bending_stiffness_Nm2 / (d.bare_omega1_rad_s * d.bare_omega1_rad_s * L4);
  out.mass_per_length_mode2 =
      w[1] * w[1] * d.bending_stiffness_Nm2 / (d.bare_omega2_rad_s * d.bare_omega2_rad_s * L4);
  out.mass_per_length_mean =
      0.5 * (out.mass_per_length_mode1 + out.mass_per_length_mode2);
  return out;
}

double IdealizedMastCrossover(const MastDataParameters& d) {
  const MastIdealization mast = IdealizeMast(d);
  const CantileverBeam beam2{d.length_m, d.bending_stiffness_Nm2, mast.mass_per_length_mode2,
                             {mast.tip_mass_kg, mast.tip_inertia_kgm2}};
  return CrossoverPoint(beam2, NaturalFrequencies(beam2, 2)[1]);
}

std::vector<TipCase> TipCases(const MastDataParameters& d,
                              const MastIdealization& mast) {
  const TipLoad loads[4] = {{0.0, 0.0},
                            {mast.tip_mass_kg, 0.0},
                            {0.0, mast.tip_inertia_kgm2},
                            {mast.tip_mass_kg, mast.tip_inertia_kgm2}};
  std::vector<TipCase> cases;
  for (const TipLoad& tip : loads) {
    const CantileverBeam beam1{d.length_m, d.bending_stiffness_Nm2,
                               mast.mass_per_length_mode1, tip};
    const CantileverBeam beam2{d.length_m, d.bending_stiffness_Nm2,
                               mast.mass_per_length_mode2, tip};
    TipCase row;
    row.tip = tip;
    row.omega1_rad_s = NaturalFrequencies(beam1, 1)[0];
    row.omega2_rad_s = NaturalFrequencies(beam2, 2)[1];
    cases.push_back(row);
  }
  return cases;
}

}  // namespace antenna
