#include "model/kinetic_energy_coefficients.h"

#include <cmath>

namespace antenna {
namespace {

// The listings' L1, L2 (FACT / CONSTANTS). They do not satisfy L1/L2 = R.
constexpr double kListingLink1LengthM = 46.575;
constexpr double kListingLink2LengthM = 14.118;

// Which of the listing's three slips to keep.
struct Slips {
  bool c2_printed_b = false;      // C2 mast part = printed B (2.27.2)
  bool c7_r_unset = false;        // C7's R undefined in the Fortran: 0
  bool c13_m3_l23 = false;        // C13's M3 part M3*L23 (not L23**2)
};

KineticEnergyCoefficients Coefficients(const SystemParameters& p, double L1,
                                       double L2, Slips slips) {
  const double LL = p.mast.length_m;
  const double MM = p.mast.mass_per_length_kg_per_m;
  const double M0 = p.mast.tip_mass_kg;
  const double L0 = p.mast.tip_offset_m;
  const double RR = p.mast.length_ratio;
  const double L23 = p.antenna.boom_length_m;
  const double LA1 = p.antenna.dish_arm_length_m;
  const double M3 = p.antenna.boom_mass_kg;
  const double M4 = p.antenna.dish_mass_kg;
  const double mL3 = MM * LL * LL * LL;
  const double R1 = RR + 1.0;

  KineticEnergyCoefficients k;
  k.normalization_kgm2 = mL3;
  auto& c = k.c;
  c[1] = std::pow(RR, 3) / (6 * std::pow(R1, 3)) + RR * RR / (2 * std::pow(R1, 3)) +
         M0 * RR * RR / (MM * LL * 2 * R1 * R1) + M3 * L1 * L1 / (2 * mL3) +
         M4 * L1 * L1 / (2 * mL3);
  const double c2_mast =
      slips.c2_printed_b
          ? std::pow(RR, 3) / (6 * std::pow(R1, 3)) +
                (M0 / (MM * LL)) * (1 + std::pow(L0 * R1 / LL, 2))
          : 1.0 / (6 * std::pow(R1, 3)) +
                (M0 / (MM * LL)) * (1 + std::pow(L0 * R1 / LL, 2)) / (2 * R1 * R1);
  c[2] = c2_mast + (M3 / (2 * mL3)) * (L2 * L2 + L23 * L23) +
         (M4 / (2 * mL3)) * (L2 * L2 + L23 * L23 + LA1 * LA1 + 2 * L23 * LA1);
  c[3] = M3 * L2 * L23 / mL3;
  c[4] = M4 * (L2 * L23 + L2 * LA1) / mL3;
  c[5] = M3 * L23 * L23 / (2 * mL3) +
         M4 * (L23 * L23 + LA1 * LA1 + 2 * L23 * LA1) / (2 * mL3);
  c[6] = M4 * LA1 * LA1 / (2 * mL3);
  const double R_c7 = slips.c7_r_unset ? 0.0 : RR;
  c[7] = R_c7 / (2 * std::pow(R1, 3)) + M0 * R_c7 / (MM * LL * R1 * R1) +
         M3 * L1 * L2 / mL3 + M4 * L1 * L2 / mL3;
  c[8] = M3 * L1 * L23 / mL3;
  c[9] = M4 * (L1 * L23 + L1 * LA1) / mL3;
  c[10] = M3 * L1 * L23 / mL3;
  c[11] = M4 * (L1 * L23 + L1 * LA1) / mL3;
  c[12] = M4 * L1 * LA1 / mL3;
  c[13] = (slips.c13_m3_l23 ? M3 * L23 : M3 * L23 * L23) / mL3 +
          M4 * (L23 * L23 + LA1 * LA1 + 2 * L23 * LA1) / mL3;
  c[14] = M3 * L2 * L23 / mL3;
  c[15] = M4 * (L2 * L23 + L2 * LA1) / mL3;
  c[16] = M4 * (LA1 * LA1 + L23 * LA1) / mL3;
  c[17] = M4 * L2 * LA1 / mL3;
  c[18] = M4 * (LA1 * LA1 + L23 * LA1) / mL3;
  return k;
}

}  // namespace

double ListingLink1Length(const MastParameters& mast) {
  return mast.listing_link1_length_m.value_or(kListingLink1LengthM);
}

double ListingLink2Length(const MastParameters& mast) {
  return mast.listing_link2_length_m.value_or(kListingLink2LengthM);
}

KineticEnergyCoefficients ListingCoefficients(const SystemParameters& p) {
  return Coefficients(p, ListingLink1Length(p.mast), ListingLink2Length(p.mast),
                      Slips{true, true, true});
}

KineticEnergyCoefficients CorrectedCoefficients(const SystemParameters& p) {
  const double R = p.mast.length_ratio, L = p.mast.length_m;
  return Coefficients(p, R * L / (R + 1), L / (R + 1), Slips{});
}

}  // namespace antenna
