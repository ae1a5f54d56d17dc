#include "model/parameters.h"

#include <cmath>
#include <cstdio>

namespace antenna {

const char* ToString(ModelVariant variant) {
  switch (variant) {
    case ModelVariant::kReport1992: return "report-1992";
    case ModelVariant::kConsistent: return "consistent";
  }
  return "unknown";
}

namespace {

// Records the first failure as "key: problem"; `name` is the field's key in
// a problem file. Every physical quantity has a documented range
// (design/inputs.md): far outside it the model is not this structure and
// its matrices lose all precision (a 1e-300 kg mass gives "results" that
// are rounding noise).
bool InRange(double value, double lo, double hi, const char* name, const char* unit,
             std::string* error) {
  if (std::isfinite(value) && value >= lo && value <= hi) return true;
  if (error) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s: must be in [%g, %g] %s, got %g", name, lo, hi, unit, value);
    *error = buf;
  }
  return false;
}

}  // namespace

bool SystemParameters::IsValid(std::string* error) const {
  const MastParameters& m = mast;
  const AntennaParameters& a = antenna;
  constexpr double kMinLength = 1e-2, kMaxLength = 1e4;  // m
  constexpr double kMinMass = 1e-2, kMaxMass = 1e7;      // kg
  constexpr double kMinStiffness = 1.0, kMaxStiffness = 1e12;  // Nm/rad
  if (!(InRange(m.length_m, kMinLength, kMaxLength, "mast.length_m", "m", error) &&
        InRange(m.mass_per_length_kg_per_m, 1e-3, 1e5, "mast.mass_per_length_kg_per_m", "kg/m", error) &&
        InRange(m.tip_mass_kg, kMinMass, kMaxMass, "mast.tip_mass_kg", "kg", error) &&
        InRange(m.tip_offset_m, kMinLength, kMaxLength, "mast.tip_offset_m", "m", error) &&
        InRange(m.length_ratio, 1e-3, 1e3, "mast.length_ratio", "", error) &&
        InRange(m.base_stiffness_Nm_per_rad, kMinStiffness, kMaxStiffness, "mast.base_stiffness_Nm_per_rad", "Nm/rad", error) &&
        InRange(m.joint_stiffness_Nm_per_rad, kMinStiffness, kMaxStiffness, "mast.joint_stiffness_Nm_per_rad", "Nm/rad", error) &&
        InRange(a.boom_length_m, kMinLength, kMaxLength, "antenna.boom_length_m", "m", error) &&
        InRange(a.boom_mass_kg, kMinMass, kMaxMass, "antenna.boom_mass_kg", "kg", error) &&
        InRange(a.dish_arm_length_m, kMinLength, kMaxLength, "antenna.dish_arm_length_m", "m", error) &&
        InRange(a.dish_mass_kg, kMinMass, kMaxMass, "antenna.dish_mass_kg", "kg", error) &&
        InRange(a.dish_stiffness_Nm_per_rad, kMinStiffness, kMaxStiffness, "antenna.dish_stiffness_Nm_per_rad", "Nm/rad", error) &&
        InRange(gimbal.stiffness_Nm_per_rad, 0.0, kMaxStiffness, "gimbal.stiffness_Nm_per_rad", "Nm/rad", error) &&
        InRange(gimbal.damping_Nms_per_rad, 0.0, 1e10, "gimbal.damping_Nms_per_rad", "Nm s/rad", error))) {
    return false;
  }
  if (m.listing_link1_length_m &&
      !InRange(*m.listing_link1_length_m, kMinLength, kMaxLength, "mast.listing_link_lengths_m", "m", error)) {
    return false;
  }
  if (m.listing_link2_length_m &&
      !InRange(*m.listing_link2_length_m, kMinLength, kMaxLength, "mast.listing_link_lengths_m", "m", error)) {
    return false;
  }
  return true;
}

bool MastDataParameters::IsValid(std::string* error) const {
  if (!(InRange(length_m, 1e-2, 1e4, "mast_data.length_m", "m", error) &&
        InRange(bending_stiffness_Nm2, 1.0, 1e14, "mast_data.bending_stiffness_Nm2", "Nm^2", error) &&
        InRange(bare_omega1_rad_s, 1e-4, 1e4, "mast_data.bare_omega1_rad_s", "rad/s", error) &&
        InRange(bare_omega2_rad_s, 1e-4, 1e4, "mast_data.bare_omega2_rad_s", "rad/s", error) &&
        InRange(offset_structure_mass_kg, 1e-2, 1e7, "mast_data.offset_structure_mass_kg", "kg", error) &&
        InRange(platform_mass_kg, 1e-2, 1e7, "mast_data.platform_mass_kg", "kg", error) &&
        InRange(offset_structure_inertia_kgm2, 0.0, 1e10, "mast_data.offset_structure_inertia_kgm2", "kg m^2", error) &&
        InRange(platform_inertia_kgm2, 0.0, 1e10, "mast_data.platform_inertia_kgm2", "kg m^2", error) &&
        InRange(platform_offset_a_m, 0.0, 1e4, "mast_data.platform_offset_a_m", "m", error) &&
        InRange(platform_offset_b_m, 0.0, 1e4, "mast_data.platform_offset_b_m", "m", error))) {
    return false;
  }
  if (!(bare_omega1_rad_s < bare_omega2_rad_s)) {
    if (error) *error = "mast_data.bare_omega2_rad_s: must be above bare_omega1_rad_s";
    return false;
  }
  return true;
}

}  // namespace antenna
