#ifndef ANTENNA_FE_BEAM_H_
#define ANTENNA_FE_BEAM_H_

// Euler-Bernoulli beam finite elements for the astro-mast (report section
// 2.2: a uniform cantilever, EI = 32.39e6 Nm^2, clamped at the Shuttle).
//
// n equal elements of length h = L/n; node i (0..n) sits at x_i = i h. Each
// element has the cubic Hermite shape functions N(xi), xi = (x - x_i)/h, of
// the nodal values (w_i, w'_i, w_{i+1}, w'_{i+1}). Its matrices come from the
// energies, integrated exactly by 4-point Gauss quadrature:
//   K_e = integral_0^h EI N''^T N'' dx   (V = 1/2 integral EI w''^2 dx)
//   M_e = integral_0^h m  N^T  N   dx    (T = 1/2 integral m w'^2 dx)
// The clamp (w_0 = w'_0 = 0) removes node 0, so the free coordinates are
// (w_1, w'_1, ..., w_n, w'_n): size 2n, node i's deflection at 2(i-1), its
// slope at 2(i-1) + 1. The eigenvalue error of this element falls as h^4
// (design/fe-model.md).

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace antenna {

using SparseMatrixd = Eigen::SparseMatrix<double>;

/// Bound on the number of elements of a mesh: 10^6 elements are 2e6
/// coordinates, about 0.5 GB for the factor of the shift-invert.
inline constexpr int kMaxBeamElements = 1000000;

/// A uniform beam clamped at x = 0, meshed with `elements` equal elements.
struct BeamMesh {
  double length_m = 60.693;               ///< L (2.10).
  double bending_stiffness_Nm2 = 32.39e6; ///< EI (section 2.2).
  double mass_per_length_kg_per_m = 15.931;  ///< m (2.12).
  int elements = 40;                      ///< n, 1..kMaxBeamElements.

  double element_length_m() const { return length_m / elements; }
  /// Number of free coordinates, 2n.
  int coordinates() const { return 2 * elements; }
  /// Errors name the field (elements, length_m, ...).
  bool IsValid(std::string* error) const;
};

/// Element matrices in the nodal order (w_a, w'_a, w_b, w'_b).
struct BeamElementMatrices {
  Eigen::Matrix4d stiffness;  ///< K_e [N/m, N, Nm] per coordinate pair
  Eigen::Matrix4d mass;       ///< M_e [kg, kg m, kg m^2]
};

/// The cubic Hermite shape functions at xi in [0, 1] of an element of length
/// h: w(xi) = N(xi) (w_a, w'_a, w_b, w'_b)^T.
Eigen::RowVector4d HermiteShape(double xi, double h);
/// d^2 N / dx^2 at xi [1/m^2 per coordinate].
Eigen::RowVector4d HermiteCurvature(double xi, double h);

/// K_e and M_e of one element from the energies by 4-point Gauss quadrature
/// (exact: the integrands are polynomials of degree <= 6).
BeamElementMatrices HermiteBeamElement(double h, double bending_stiffness_Nm2,
                                       double mass_per_length);

/// Global M and K (2n x 2n, sparse, symmetric, both triangles stored).
struct BeamMatrices {
  SparseMatrixd mass;
  SparseMatrixd stiffness;
};

/// Assembles the clamped beam. Throws std::invalid_argument if the mesh
/// fails IsValid.
BeamMatrices AssembleClampedBeam(const BeamMesh& mesh);

/// Index of node i's deflection (i = 1..n) and slope.
inline int DeflectionIndex(int node) { return 2 * (node - 1); }
inline int SlopeIndex(int node) { return 2 * (node - 1) + 1; }

/// The deflection w(x) as a linear function of the coordinates: the
/// (index, weight) pairs of the element holding x (0 <= x <= L; the clamped
/// node's coordinates are zero and left out).
std::vector<std::pair<int, double>> DeflectionAt(const BeamMesh& mesh, double x_m);

}  // namespace antenna

#endif  // ANTENNA_FE_BEAM_H_
