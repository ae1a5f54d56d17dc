#ifndef ANTENNA_MODEL_PARAMETERS_H_
#define ANTENNA_MODEL_PARAMETERS_H_

// Physical parameters of the astro-mast antenna system (report sections 2.3,
// 2.4, 4.4). Every default is the report's value, named with its source, so a
// problem file only states what differs. Units are in the member names.

#include <optional>
#include <string>

namespace antenna {

/// The two model variants (see design/model.md).
enum class ModelVariant {
  /// Exactly the coefficients of the report's Fortran listings (constants
  /// block of IVP, IVPC, EIGEN, EIGOP), slips included, with the listing's
  /// link lengths and the report's motor forces Q = (0, -M, +M, 0).
  kReport1992,
  /// The kinetic energy the report writes down, (2.15), (2.17), (2.23),
  /// (3.2.a), (3.4.a), with L1, L2 from R, and the motor force Q = (0, 0, +M, 0)
  /// from the virtual work of the gimbal torque.
  kConsistent,
};

const char* ToString(ModelVariant variant);

/// Double-pendulum mast (section 2.3, Fig. 2.5): two uniform rigid links of
/// total length L, torsion springs lambda1 at the base and lambda2 between the
/// links, and the offset structure as a lumped mass M0 on a massless link L0
/// perpendicular to link 2.
struct MastParameters {
  double length_m = 60.693;                   ///< L, (2.10).
  double mass_per_length_kg_per_m = 15.931;   ///< m, (2.12).
  double tip_mass_kg = 274.58;                ///< M0, (2.1).
  double tip_offset_m = 3.150;                ///< L0, (2.5).
  double length_ratio = 3.237;                ///< R = L1/L2, identified in 2.3.
  double base_stiffness_Nm_per_rad = 1.867e6; ///< lambda1, identified in 2.3.
  double joint_stiffness_Nm_per_rad = 1.150e6;///< lambda2 (the listings' 1.150E6).
  /// L1, L2 as typed in the listings (46.575, 14.118 m). Used by the
  /// report-1992 variant only; the consistent variant takes L1 = RL/(R+1),
  /// L2 = L/(R+1) (2.24). Unset means the listing's values.
  std::optional<double> listing_link1_length_m;
  std::optional<double> listing_link2_length_m;
};

/// Antenna as a double pendulum (section 2.4, Fig. 2.14): a massless boom L23
/// from the gimbal with the beam's mass M3 at its end, then a massless link
/// Ls1 to the dish mass M4, with bending spring lambda4 between them.
struct AntennaParameters {
  double boom_length_m = 5.220;                 ///< L23.
  double boom_mass_kg = 59.453;                 ///< M3.
  double dish_arm_length_m = 11.432;            ///< Ls1 (LA1 of the listings).
  double dish_mass_kg = 362.522;                ///< M4.
  double dish_stiffness_Nm_per_rad = 7.1442e4;  ///< lambda4.
};

/// The gimbal hinge after the maneuver (section 4.2, 4.4): a torsion spring
/// lambda3 (blocked hinge, case 2) and a viscous damper D (motor on short
/// circuit, case 3). Both zero is the free hinge (case 1).
struct GimbalParameters {
  double stiffness_Nm_per_rad = 0.0;     ///< lambda3.
  double damping_Nms_per_rad = 0.0;      ///< D.
};

/// Everything the 4-degree-of-freedom model needs.
struct SystemParameters {
  MastParameters mast;
  AntennaParameters antenna;
  GimbalParameters gimbal;

  /// True if the parameters describe a physical system: positive masses,
  /// lengths and mast stiffnesses, non-negative gimbal spring and damper.
  /// On failure `error` names the offending field (as in the problem file).
  bool IsValid(std::string* error) const;
};

/// Inputs of the mast idealisation (section 2.2, NASA data of Ref. 1): the
/// bare mast, the offset structure (mass m3, inertia I3) and the payload
/// platform (mass m4, inertia I4) with the lengths a, b of Fig. 2.2.
struct MastDataParameters {
  double length_m = 60.693;                     ///< L.
  double bending_stiffness_Nm2 = 32.39e6;       ///< EI (errata: the E6 matters).
  double bare_omega1_rad_s = 1.294;             ///< First mode of the mast alone.
  double bare_omega2_rad_s = 9.022;             ///< Second mode of the mast alone.
  double offset_structure_mass_kg = 102.409;    ///< m3.
  double platform_mass_kg = 172.176;            ///< m4.
  double offset_structure_inertia_kgm2 = 810.683;  ///< I3.
  double platform_inertia_kgm2 = 31.54;         ///< I4.
  double platform_offset_a_m = 0.358;           ///< a.
  double platform_offset_b_m = 3.327;           ///< b.

  bool IsValid(std::string* error) const;
};

}  // namespace antenna

#endif  // ANTENNA_MODEL_PARAMETERS_H_
