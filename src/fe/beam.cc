#include "fe/beam.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace antenna {

bool BeamMesh::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(std::isfinite(length_m) && length_m > 0.0)) return fail("length_m: must be positive");
  if (!(std::isfinite(bending_stiffness_Nm2) && bending_stiffness_Nm2 > 0.0))
    return fail("bending_stiffness_Nm2: must be positive");
  if (!(std::isfinite(mass_per_length_kg_per_m) && mass_per_length_kg_per_m > 0.0))
    return fail("mass_per_length_kg_per_m: must be positive");
  if (elements < 1 || elements > kMaxBeamElements)
    return fail("elements: must be between 1 and " + std::to_string(kMaxBeamElements));
  return true;
}

Eigen::RowVector4d HermiteShape(double xi, double h) {
  const double x2 = xi * xi, x3 = x2 * xi;
  return {1.0 - 3.0 * x2 + 2.0 * x3, h * (xi - 2.0 * x2 + x3), 3.0 * x2 - 2.0 * x3, h * (x3 - x2)};
}

Eigen::RowVector4d HermiteCurvature(double xi, double h) {
  const double h2 = h * h;
  return {(12.0 * xi - 6.0) / h2, (6.0 * xi - 4.0) / h, (6.0 - 12.0 * xi) / h2, (6.0 * xi - 2.0) / h};
}

BeamElementMatrices HermiteBeamElement(double h, double ei, double m) {
  // Gauss-Legendre, 4 points on [-1, 1], mapped to xi in [0, 1].
  static constexpr double kT[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                   0.8611363115940526};
  static constexpr double kW[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                   0.3478548451374538};
  BeamElementMatrices e;
  e.stiffness.setZero();
  e.mass.setZero();
  for (int g = 0; g < 4; ++g) {
    const double xi = 0.5 * (1.0 + kT[g]);
    const double w = 0.5 * kW[g] * h;  // dx = h dxi
    const Eigen::RowVector4d n = HermiteShape(xi, h), b = HermiteCurvature(xi, h);
    e.stiffness += w * ei * b.transpose() * b;
    e.mass += w * m * n.transpose() * n;
  }
  return e;
}

BeamMatrices AssembleClampedBeam(const BeamMesh& mesh) {
  std::string error;
  if (!mesh.IsValid(&error)) throw std::invalid_argument("beam mesh: " + error);
  const int n = mesh.elements, size = mesh.coordinates();
  const BeamElementMatrices e =
      HermiteBeamElement(mesh.element_length_m(), mesh.bending_stiffness_Nm2, mesh.mass_per_length_kg_per_m);
  std::vector<Eigen::Triplet<double>> k, m;
  k.reserve(16 * static_cast<size_t>(n));
  m.reserve(16 * static_cast<size_t>(n));
  for (int el = 0; el < n; ++el) {
    // Element el joins nodes el and el + 1; node 0 is clamped (index -1, -1).
    const int idx[4] = {el == 0 ? -1 : DeflectionIndex(el), el == 0 ? -1 : SlopeIndex(el),
                        DeflectionIndex(el + 1), SlopeIndex(el + 1)};
    for (int a = 0; a < 4; ++a) {
      if (idx[a] < 0) continue;
      for (int b = 0; b < 4; ++b) {
        if (idx[b] < 0) continue;
        k.emplace_back(idx[a], idx[b], e.stiffness(a, b));
        m.emplace_back(idx[a], idx[b], e.mass(a, b));
      }
    }
  }
  BeamMatrices out;
  out.stiffness.resize(size, size);
  out.mass.resize(size, size);
  out.stiffness.setFromTriplets(k.begin(), k.end());
  out.mass.setFromTriplets(m.begin(), m.end());
  return out;
}

std::vector<std::pair<int, double>> DeflectionAt(const BeamMesh& mesh, double x) {
  if (!(x >= 0.0 && x <= mesh.length_m)) throw std::invalid_argument("beam: position outside the mast");
  const double h = mesh.element_length_m();
  const int el = std::min(static_cast<int>(std::floor(x / h)), mesh.elements - 1);
  const double xi = (x - el * h) / h;
  const Eigen::RowVector4d n = HermiteShape(xi, h);
  std::vector<std::pair<int, double>> out;
  if (el > 0) {
    out.emplace_back(DeflectionIndex(el), n(0));
    out.emplace_back(SlopeIndex(el), n(1));
  }
  out.emplace_back(DeflectionIndex(el + 1), n(2));
  out.emplace_back(SlopeIndex(el + 1), n(3));
  return out;
}

}  // namespace antenna
