#ifndef ANTENNA_FE_FE_ANALYSIS_H_
#define ANTENNA_FE_FE_ANALYSIS_H_

// What the finite-element mast is used for: the cantilever of section 2.2
// (table 2.2 and the crossover point) and the whole system's modes, open
// and closed loop, on a modal reduction of its lowest modes.

#include <vector>

#include <Eigen/Core>

#include "design/closed_loop.h"
#include "fe/fe_system.h"
#include "linear/state_space.h"
#include "fe/sparse_modes.h"
#include "model/cantilever.h"

namespace antenna {

/// The clamped beam of `beam` on `elements` elements with the tip mass on
/// the top deflection and the tip's rotary inertia on the top slope (the
/// free-end conditions of (2.8)).
BeamMatrices AssembleCantilever(const CantileverBeam& beam, int elements);

/// The first zero crossing of a mode shape along the mast, as x/L (the
/// crossover point K of section 2.2), from the Hermite interpolation inside
/// the element where the deflection first changes sign; negative if it
/// does not change sign.
double CrossoverOfShape(const BeamMesh& mesh, const Eigen::VectorXd& shape);

struct FeCantileverModes {
  SparseModes modes;
  std::vector<double> omega_rad_s;  ///< ascending, size = modes asked for
  double crossover_x_over_L = -1.0; ///< of the second mode, if asked for >= 2
};

/// The lowest `modes` modes of the FE cantilever (shift -1 rad^2/s^2).
/// Throws std::runtime_error if the eigen-solution does not converge.
FeCantileverModes SolveFeCantilever(const CantileverBeam& beam, int elements, int modes);

/// The beam's strain energy 1/2 integral EI w''^2 dx [J] of the coordinates q
/// (its first 2n entries are the beam's), summed element by element from the
/// curvature at the Gauss points. The assembled K loses about eps n^4 of
/// the lowest eigenvalues to the rounding of its entries (EI/h^3 against
/// EI/L^3); an element's curvature loses about eps n.
double BeamStrainEnergy(const BeamMesh& mesh, const Eigen::VectorXd& q);

/// Replaces each eigenvalue by the Rayleigh quotient 2 V(phi) / phi^T M phi
/// with V from BeamStrainEnergy plus, for the system, 1/2 lambda3 th3^2 +
/// 1/2 lambda4 th4^2; keeps the order ascending. The quotient's error is
/// second order in the vector's: on the cantilever at 1024 elements the
/// first frequency's error falls from 1.2e-4 (Lanczos' Ritz value) to 2e-10
/// (design/fe-model.md).
void RefineEigenvaluesByEnergy(const FeSystem& system, SparseModes* modes);
void RefineEigenvaluesByEnergy(const BeamMesh& mesh, const SparseMatrixd& mass, SparseModes* modes);

/// The system on its lowest r modes, q = Phi eta with Phi^T M Phi = I:
///   eta'' + D_r eta' + Omega^2 eta = beta u,  Theta = S_r eta.
struct FeModalModel {
  Eigen::VectorXd omega2;   ///< Omega^2 [rad^2/s^2] (r)
  Eigen::MatrixXd damping;  ///< D_r = Phi^T C Phi (r x r)
  Eigen::VectorXd input;    ///< beta = Phi^T b (r)
  Eigen::MatrixXd sensors;  ///< S_r = S Phi (4 x r)

  int modes() const { return static_cast<int>(omega2.size()); }
  /// The first r modes.
  FeModalModel Truncated(int r) const;
};

/// Projects `system` on the columns of `shapes` (N x r, M-orthonormal) with
/// the sensor matrix `sensors` (4 x N, FeSensorMatrix).
FeModalModel ReduceToModes(const FeSystem& system, const Eigen::VectorXd& omega2, const Eigen::MatrixXd& shapes,
                           const Eigen::MatrixXd& sensors);

/// Adds modal (structural) damping 2 zeta omega_i to the diagonal of D_r:
/// the report's model has none (zeta = 0); a lattice mast has a few tenths
/// of a percent. Rigid-body modes (omega = 0) get none. zeta in [0, 1).
void AddModalDamping(double damping_ratio, FeModalModel* model);

/// The first-order matrix of x = (eta, eta') with the 4-DOF state feedback
/// u = -k . (Theta, Theta') = -k . (S_r eta, S_r eta') (5.37 in SI; no
/// feedback if `gains_si` is null):
///   [[0, I], [-Omega^2 - beta k_d^T S_r, -D_r - beta k_v^T S_r]]   (2r x 2r)
Eigen::MatrixXd ModalStateMatrix(const FeModalModel& model, const Vector8d* gains_si);

/// The modal model as a system of x = (eta, eta') (states eta1 ...,
/// eta1_rate ...: M-orthonormal coordinates, Phi^T M Phi = I): the motor torque
/// (kMotorTorqueName, Nm) its one input, the sensors' angles and rates its
/// outputs Theta = S_r eta, Theta' = S_r eta' under the 4-DOF design
/// states' names (DesignStateNames(): th1_rad ... th4_rate_rad_s), so that
/// a controller designed on the 4-DOF model connects by name.
/// Feedback(FeModalSystem(m), StateFeedbackController(k)).a is
/// ModalStateMatrix(m, &k).
StateSpaceSystem FeModalSystem(const FeModalModel& model);

/// `v` sorted by modulus, then by imaginary part (moduli equal to 1e-12
/// relative count as equal).
Eigen::VectorXcd SortByModulus(const Eigen::VectorXcd& v);

/// Eigenvalues of a real matrix sorted by modulus, then by imaginary part.
/// Throws std::runtime_error if the QR iteration fails.
Eigen::VectorXcd EigenvaluesByModulus(const Eigen::MatrixXd& a);

}  // namespace antenna

#endif  // ANTENNA_FE_FE_ANALYSIS_H_
