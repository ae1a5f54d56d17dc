#include "model/antenna_model.h"

#include <stdexcept>
#include <string>

namespace antenna {

AntennaModel::AntennaModel(const SystemParameters& parameters,
                           ModelVariant variant)
    : parameters_(parameters), variant_(variant) {
  std::string error;
  if (!parameters_.IsValid(&error)) throw std::invalid_argument(error);
  const MastParameters& mast = parameters_.mast;
  const double R = mast.length_ratio, L = mast.length_m;
  geometry_.tip_offset_m = mast.tip_offset_m;
  geometry_.boom_length_m = parameters_.antenna.boom_length_m;
  geometry_.dish_arm_length_m = parameters_.antenna.dish_arm_length_m;
  normalization_kgm2_ = mast.mass_per_length_kg_per_m * L * L * L;
  if (variant_ == ModelVariant::kReport1992) {
    geometry_.link1_length_m = ListingLink1Length(mast);
    geometry_.link2_length_m = ListingLink2Length(mast);
    listing_ = ListingCoefficients(parameters_);
  } else {
    if (mast.listing_link1_length_m || mast.listing_link2_length_m) {
      throw std::invalid_argument(
          "mast.listing_link_lengths_m belongs to the report-1992 variant; the "
          "consistent variant takes L1, L2 from length_ratio");
    }
    geometry_.link1_length_m = R * L / (R + 1.0);  // (2.24)
    geometry_.link2_length_m = L / (R + 1.0);
  }
  const SystemParameters& p = parameters_;
  stiffness_ = SpringStiffness(p.mast.base_stiffness_Nm_per_rad, p.mast.joint_stiffness_Nm_per_rad,
                               p.gimbal.stiffness_Nm_per_rad, p.antenna.dish_stiffness_Nm_per_rad);
  const Eigen::Vector4d d(0, 0, 1, 0);  // F = 1/2 D th3'^2 (4.8)
  damping_ = p.gimbal.damping_Nms_per_rad * d * d.transpose();
}

double AntennaModel::KineticEnergy(const Eigen::Vector4d& q,
                                   const Eigen::Vector4d& qd) const {
  return 0.5 * qd.dot(MassMatrix(q) * qd);
}

double AntennaModel::PotentialEnergy(const Eigen::Vector4d& q,
                                     double gimbal_rest_rad) const {
  // Every spring is linear in q; only lambda3 has a non-zero rest angle, so
  // V = 1/2 (q - q_rest)^T K (q - q_rest) with q_rest = (0, 0, rest, 0).
  const Eigen::Vector4d dq = q - Eigen::Vector4d(0.0, 0.0, gimbal_rest_rad, 0.0);
  return 0.5 * dq.dot(stiffness_ * dq);
}

Eigen::Vector4d AntennaModel::PotentialGradient(const Eigen::Vector4d& q,
                                                double gimbal_rest_rad) const {
  return stiffness_ * (q - Eigen::Vector4d(0.0, 0.0, gimbal_rest_rad, 0.0));
}

double AntennaModel::RigidAntennaInertia() const {
  const AntennaParameters& a = parameters_.antenna;
  const double arm = a.boom_length_m + a.dish_arm_length_m;
  return a.boom_length_m * a.boom_length_m * a.boom_mass_kg + arm * arm * a.dish_mass_kg;
}

Eigen::Matrix4d AntennaModel::StiffnessMatrix() const { return stiffness_; }

Eigen::Matrix4d AntennaModel::DampingMatrix() const { return damping_; }

Eigen::Vector4d AntennaModel::MotorInputVector() const {
  if (variant_ == ModelVariant::kReport1992) return {0.0, -1.0, 1.0, 0.0};
  return {0.0, 0.0, 1.0, 0.0};
}

}  // namespace antenna
