#ifndef ANTENNA_LINEAR_LINEARIZATION_H_
#define ANTENNA_LINEAR_LINEARIZATION_H_

// Linearization of the 4-DOF model at a constant pitch angle (section 4.2).

#include <Eigen/Core>

#include "model/antenna_model.h"

namespace antenna {

/// M dq'' + C dq' + K dq = b u about q0 = (0, 0, alpha, 0), q0' = 0, with
/// dq = q - q0 (th3' = th3 - alpha, (4.1)). Matrices in SI units.
struct LinearizedSystem {
  double pitch_angle_rad = 0.0;
  Eigen::Matrix4d mass;       ///< M = M(q0) [kg m^2] (4.15)
  Eigen::Matrix4d damping;    ///< C [Nm s/rad] (4.17)
  Eigen::Matrix4d stiffness;  ///< K [Nm/rad] (4.16)
  Eigen::Vector4d input;      ///< b [-]: generalized force per Nm of motor torque

  /// A = [[M, 0], [0, M]] (4.20), 8x8.
  Eigen::Matrix<double, 8, 8> FirstOrderA() const;
  /// B = [[0, M], [-K, -C]] (4.20), 8x8; z = (dq, dq').
  Eigen::Matrix<double, 8, 8> FirstOrderB() const;
  /// The input column of the first-order form A z' = B z + [0; b] u.
  Eigen::Matrix<double, 8, 1> FirstOrderInput() const;
};

/// Linearizes the model at rest at pitch angle alpha [rad] (default pi/2).
/// T is quadratic in q', so at q' = 0 it contributes only M(q0): K and C come
/// from V and F alone. Throws std::invalid_argument if M(q0) is not
/// symmetric positive definite.
LinearizedSystem Linearize(const AntennaModel& model, double pitch_angle_rad);

}  // namespace antenna

#endif  // ANTENNA_LINEAR_LINEARIZATION_H_
