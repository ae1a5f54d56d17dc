#ifndef ANTENNA_FE_FE_SYSTEM_H_
#define ANTENNA_FE_FE_SYSTEM_H_

// The astro-mast antenna system on a finite-element mast, linearized at rest
// at a pitch angle alpha: the higher-fidelity check of the 4-DOF model.
//
// Coordinates (size N = 2n + 2): the beam's (w_1, w'_1, ..., w_n, w'_n)
// (fe/beam.h), then th3 - alpha (the gimbal angle relative to the mast top)
// and th4 (the dish bending angle). The offset structure, the boom and the
// dish are the 4-DOF model's bodies on the mast top: their mass matrix is
// the 4-DOF model's own kinematics (MastMassMatrix for M0 on L0,
// AntennaMassMatrix for M3, M4) evaluated with the geometry L1 = 1, L2 = 0,
// so that its first two coordinates are the top deflection w_n and slope
// w'_n (for the 4-DOF mast, w_n = L1 th1 + L2 th2 and w'_n = th2). The
// gimbal spring lambda3 and damper D act on th3, the dish spring lambda4 on
// th4, and the motor's virtual work u d(th3) gives the input b = e_th3.
//
//   M q'' + C q' + K q = b u       (N x N sparse, b: N)

#include <string>

#include <Eigen/Core>

#include "fe/beam.h"
#include "model/mast_sensors.h"
#include "model/parameters.h"

namespace antenna {

/// The system on a mesh of the mast. Parameters come from the 4-DOF
/// model's SystemParameters (length, M0, L0, antenna, gimbal); the beam adds
/// EI and the mass per length.
struct FeSystem {
  BeamMesh mesh;
  double pitch_angle_rad = 0.0;
  SparseMatrixd mass;       ///< M [kg, kg m, kg m^2]
  SparseMatrixd stiffness;  ///< K
  SparseMatrixd damping;    ///< C: D on th3
  Eigen::VectorXd input;    ///< b: generalized force per Nm of motor torque

  int size() const { return mesh.coordinates() + 2; }
  int top_deflection() const { return DeflectionIndex(mesh.elements); }
  int top_slope() const { return SlopeIndex(mesh.elements); }
  int gimbal() const { return mesh.coordinates(); }
  int dish() const { return mesh.coordinates() + 1; }
};

/// The 4x4 mass matrix of the mast-top bodies (M0, M3, M4) in the
/// coordinates (w_n, w'_n, th3, th4) at pitch alpha, from the 4-DOF
/// model's velocity expressions.
Eigen::Matrix4d TopBodiesMass(const SystemParameters& parameters, double pitch_angle_rad);

/// Assembles the system. `mesh.length_m` must equal the model's mast length.
/// Throws std::invalid_argument for a mesh or parameters that fail IsValid.
FeSystem AssembleFeSystem(const SystemParameters& parameters, const BeamMesh& mesh, double pitch_angle_rad);

/// Theta = S q (4 x N): th1, th2 from w(L) and w(kL) through the transform
/// above, th3 and th4 from the gimbal and the dish spring. The rates are
/// Theta' = S q'.
Eigen::MatrixXd FeSensorMatrix(const FeSystem& system, const MastSensorGeometry& geometry);

}  // namespace antenna

#endif  // ANTENNA_FE_FE_SYSTEM_H_
