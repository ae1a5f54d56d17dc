#include "io/json_format.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "model/kinetic_energy_coefficients.h"

namespace antenna {

using nlohmann::json;

json ComplexJson(const std::complex<double>& z) { return json::array({z.real(), z.imag()}); }

json MatrixJson(const Eigen::Matrix4d& m) {
  json rows = json::array();
  for (int i = 0; i < 4; ++i) {
    json row = json::array();
    for (int j = 0; j < 4; ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

json VectorJson(const Eigen::Matrix<double, 8, 1>& v) {
  return json(std::vector<double>(v.data(), v.data() + 8));
}

json StateJson(const State& x) { return json(std::vector<double>(x.begin(), x.end())); }

json IntegratorJson(const IntegratorOptions& o, const IntegrationResult& r) {
  json j = {{"name", ToString(o.method)},
            {"rtol", o.relative_tolerance},
            {"atol", o.absolute_tolerance},
            {"max_steps", o.max_steps},
            {"steps", r.stats.steps},
            {"rhs_evaluations", r.stats.rhs_evaluations},
            {"termination", ToString(r.termination)}};
  if (!r.message.empty()) j["message"] = r.message;
  if (!r.t.empty()) j["last_output_time_s"] = r.t.back();
  return j;
}

std::string CsvNumber(double v) {
  if (!std::isfinite(v)) throw std::logic_error("a non-finite number in a CSV table");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string CsvExact(double v) {
  if (!std::isfinite(v)) throw std::logic_error("a non-finite number in a CSV table");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void RequireFinite(const json& j, const std::string& path) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    throw std::logic_error("summary value " + (path.empty() ? std::string("/") : path) + " is not finite");
  }
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) RequireFinite(it.value(), path + "/" + it.key());
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) RequireFinite(j[i], path + "/" + std::to_string(i));
  }
}

nlohmann::json SystemParametersJson(ModelVariant variant, const SystemParameters& p) {
  nlohmann::json j;
  j["variant"] = ToString(variant);
  j["mast"] = {{"length_m", p.mast.length_m},
               {"mass_per_length_kg_per_m", p.mast.mass_per_length_kg_per_m},
               {"tip_mass_kg", p.mast.tip_mass_kg},
               {"tip_offset_m", p.mast.tip_offset_m},
               {"length_ratio", p.mast.length_ratio},
               {"base_stiffness_Nm_per_rad", p.mast.base_stiffness_Nm_per_rad},
               {"joint_stiffness_Nm_per_rad", p.mast.joint_stiffness_Nm_per_rad}};
  // The report-1992 variant always uses the listing's L1, L2 (given, or its
  // defaults); the consistent variant takes them from length_ratio.
  if (variant == ModelVariant::kReport1992) {
    j["mast"]["listing_link_lengths_m"] = {ListingLink1Length(p.mast), ListingLink2Length(p.mast)};
  }
  j["antenna"] = {{"boom_length_m", p.antenna.boom_length_m},
                  {"boom_mass_kg", p.antenna.boom_mass_kg},
                  {"dish_arm_length_m", p.antenna.dish_arm_length_m},
                  {"dish_mass_kg", p.antenna.dish_mass_kg},
                  {"dish_stiffness_Nm_per_rad", p.antenna.dish_stiffness_Nm_per_rad}};
  j["gimbal"] = {{"stiffness_Nm_per_rad", p.gimbal.stiffness_Nm_per_rad},
                 {"damping_Nms_per_rad", p.gimbal.damping_Nms_per_rad}};
  return j;
}

}  // namespace antenna
