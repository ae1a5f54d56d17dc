#include "fe/fe_system.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

#include "model/antenna_model.h"

namespace antenna {

Eigen::Matrix4d TopBodiesMass(const SystemParameters& p, double pitch_angle_rad) {
  // L1 = 1, L2 = 0: V2 = q'_0, the top's lateral velocity; th2 = q_1 the slope.
  const ModelGeometry<double> top{1.0, 0.0, p.mast.tip_offset_m, p.antenna.boom_length_m,
                                  p.antenna.dish_arm_length_m};
  const Eigen::Vector4d q0(0.0, 0.0, pitch_angle_rad, 0.0);
  return MastMassMatrix(top, 0.0, p.mast.tip_mass_kg) + AntennaMassMatrix(top, p.antenna, q0);
}

FeSystem AssembleFeSystem(const SystemParameters& p, const BeamMesh& mesh, double pitch_angle_rad) {
  std::string error;
  if (!p.IsValid(&error)) throw std::invalid_argument("model: " + error);
  if (!mesh.IsValid(&error)) throw std::invalid_argument("fe: " + error);
  if (std::abs(mesh.length_m - p.mast.length_m) > 1e-12 * p.mast.length_m)
    throw std::invalid_argument("fe: the mesh's length is not the model's mast length");
  FeSystem s;
  s.mesh = mesh;
  s.pitch_angle_rad = pitch_angle_rad;
  const BeamMatrices beam = AssembleClampedBeam(mesh);
  const int n = s.size();
  const int top[4] = {s.top_deflection(), s.top_slope(), s.gimbal(), s.dish()};

  const Eigen::Matrix4d m_top = TopBodiesMass(p, pitch_angle_rad);
  // The springs and the damper of the 4-DOF model on its own coordinates
  // th3, th4 (the mast springs lambda1, lambda2 are the beam's EI here).
  const Eigen::Matrix4d k_top = SpringStiffness(0.0, 0.0, p.gimbal.stiffness_Nm_per_rad,
                                                p.antenna.dish_stiffness_Nm_per_rad);
  std::vector<Eigen::Triplet<double>> m, k, c;
  m.reserve(beam.mass.nonZeros() + 16);
  k.reserve(beam.stiffness.nonZeros() + 16);
  for (int col = 0; col < beam.mass.outerSize(); ++col) {
    for (SparseMatrixd::InnerIterator it(beam.mass, col); it; ++it) m.emplace_back(it.row(), it.col(), it.value());
    for (SparseMatrixd::InnerIterator it(beam.stiffness, col); it; ++it)
      k.emplace_back(it.row(), it.col(), it.value());
  }
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      if (m_top(a, b) != 0.0) m.emplace_back(top[a], top[b], m_top(a, b));
      if (k_top(a, b) != 0.0) k.emplace_back(top[a], top[b], k_top(a, b));
    }
  }
  if (p.gimbal.damping_Nms_per_rad != 0.0) c.emplace_back(s.gimbal(), s.gimbal(), p.gimbal.damping_Nms_per_rad);
  s.mass.resize(n, n);
  s.stiffness.resize(n, n);
  s.damping.resize(n, n);
  s.mass.setFromTriplets(m.begin(), m.end());
  s.stiffness.setFromTriplets(k.begin(), k.end());
  s.damping.setFromTriplets(c.begin(), c.end());
  // Virtual work of the gimbal torque: delta W = u delta(th3).
  s.input = Eigen::VectorXd::Unit(n, s.gimbal());
  return s;
}

Eigen::MatrixXd FeSensorMatrix(const FeSystem& s, const MastSensorGeometry& g) {
  if (std::abs(g.link1_length_m + g.link2_length_m - s.mesh.length_m) > 1e-3 * s.mesh.length_m)
    throw std::invalid_argument("sensors: L1 + L2 is not the mesh's mast length");
  const Eigen::Matrix2d t_inv = MastSensorTransform(g).inverse();
  // Rows of x = (w(L), w(kL)) in the coordinates.
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(2, s.size());
  for (const auto& [index, weight] : DeflectionAt(s.mesh, s.mesh.length_m)) x(0, index) += weight;
  for (const auto& [index, weight] : DeflectionAt(s.mesh, g.crossover_m)) x(1, index) += weight;
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(4, s.size());
  out.topRows(2) = t_inv * x;
  out(2, s.gimbal()) = 1.0;
  out(3, s.dish()) = 1.0;
  return out;
}

}  // namespace antenna
