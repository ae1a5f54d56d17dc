#include "model/parameters.h"

#include <cmath>

namespace antenna {

const char* ToString(ModelVariant variant) {
  switch (variant) {
    case ModelVariant::kReport1992: return "report-1992";
    case ModelVariant::kConsistent: return "consistent";
  }
  return "unknown";
}

namespace {

// Records the first failure; `name` is the field's key in a problem file.
bool Positive(double value, const char* name, std::string* error) {
  if (std::isfinite(value) && value > 0.0) return true;
  if (error) *error = std::string(name) + " must be positive";
  return false;
}

bool NonNegative(double value, const char* name, std::string* error) {
  if (std::isfinite(value) && value >= 0.0) return true;
  if (error) *error = std::string(name) + " must be non-negative";
  return false;
}

}  // namespace

bool SystemParameters::IsValid(std::string* error) const {
  const MastParameters& m = mast;
  const AntennaParameters& a = antenna;
  if (!(Positive(m.length_m, "mast.length_m", error) &&
        Positive(m.mass_per_length_kg_per_m, "mast.mass_per_length_kg_per_m", error) &&
        Positive(m.tip_mass_kg, "mast.tip_mass_kg", error) &&
        Positive(m.tip_offset_m, "mast.tip_offset_m", error) &&
        Positive(m.length_ratio, "mast.length_ratio", error) &&
        Positive(m.base_stiffness_Nm_per_rad, "mast.base_stiffness_Nm_per_rad", error) &&
        Positive(m.joint_stiffness_Nm_per_rad, "mast.joint_stiffness_Nm_per_rad", error) &&
        Positive(a.boom_length_m, "antenna.boom_length_m", error) &&
        Positive(a.boom_mass_kg, "antenna.boom_mass_kg", error) &&
        Positive(a.dish_arm_length_m, "antenna.dish_arm_length_m", error) &&
        Positive(a.dish_mass_kg, "antenna.dish_mass_kg", error) &&
        Positive(a.dish_stiffness_Nm_per_rad, "antenna.dish_stiffness_Nm_per_rad", error) &&
        NonNegative(gimbal.stiffness_Nm_per_rad, "gimbal.stiffness_Nm_per_rad", error) &&
        NonNegative(gimbal.damping_Nms_per_rad, "gimbal.damping_Nms_per_rad", error))) {
    return false;
  }
  if (m.listing_link1_length_m &&
      !Positive(*m.listing_link1_length_m, "mast.listing_link_lengths_m[0]", error)) {
    return false;
  }
  if (m.listing_link2_length_m &&
      !Positive(*m.listing_link2_length_m, "mast.listing_link_lengths_m[1]", error)) {
    return false;
  }
  return true;
}

bool MastDataParameters::IsValid(std::string* error) const {
  if (!(Positive(length_m, "mast_data.length_m", error) &&
        Positive(bending_stiffness_Nm2, "mast_data.bending_stiffness_Nm2", error) &&
        Positive(bare_omega1_rad_s, "mast_data.bare_omega1_rad_s", error) &&
        Positive(bare_omega2_rad_s, "mast_data.bare_omega2_rad_s", error) &&
        Positive(offset_structure_mass_kg, "mast_data.offset_structure_mass_kg", error) &&
        Positive(platform_mass_kg, "mast_data.platform_mass_kg", error) &&
        NonNegative(offset_structure_inertia_kgm2, "mast_data.offset_structure_inertia_kgm2", error) &&
        NonNegative(platform_inertia_kgm2, "mast_data.platform_inertia_kgm2", error) &&
        NonNegative(platform_offset_a_m, "mast_data.platform_offset_a_m", error) &&
        NonNegative(platform_offset_b_m, "mast_data.platform_offset_b_m", error))) {
    return false;
  }
  if (!(bare_omega1_rad_s < bare_omega2_rad_s)) {
    if (error) *error = "mast_data.bare_omega1_rad_s must be below bare_omega2_rad_s";
    return false;
  }
  return true;
}

}  // namespace antenna
