#include "fe/fe_analysis.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "design/controller.h"

namespace antenna {

BeamMatrices AssembleCantilever(const CantileverBeam& beam, int elements) {
  BeamMesh mesh;
  mesh.length_m = beam.length_m;
  mesh.bending_stiffness_Nm2 = beam.bending_stiffness_Nm2;
  mesh.mass_per_length_kg_per_m = beam.mass_per_length_kg_per_m;
  mesh.elements = elements;
  BeamMatrices b = AssembleClampedBeam(mesh);
  b.mass.coeffRef(DeflectionIndex(elements), DeflectionIndex(elements)) += beam.tip.mass_kg;
  b.mass.coeffRef(SlopeIndex(elements), SlopeIndex(elements)) += beam.tip.inertia_kgm2;
  return b;
}

double CrossoverOfShape(const BeamMesh& mesh, const Eigen::VectorXd& shape) {
  const double h = mesh.element_length_m();
  // The deflection leaves the clamp as x^2: its sign there is that of the
  // first node's deflection.
  const double sign0 = shape(DeflectionIndex(1)) >= 0.0 ? 1.0 : -1.0;
  for (int el = 0; el < mesh.elements; ++el) {
    const Eigen::Vector4d nodal(el == 0 ? 0.0 : shape(DeflectionIndex(el)), el == 0 ? 0.0 : shape(SlopeIndex(el)),
                                shape(DeflectionIndex(el + 1)), shape(SlopeIndex(el + 1)));
    auto w = [&](double xi) { return sign0 * HermiteShape(xi, h).dot(nodal); };
    // Sample the cubic inside the element: it may cross and recross between nodes.
    constexpr int kSamples = 16;
    double lo = el == 0 ? 1.0 / kSamples : 0.0;
    for (int s = 1; s <= kSamples; ++s) {
      const double hi = static_cast<double>(s) / kSamples;
      if (hi <= lo) continue;
      if (w(hi) < 0.0) {
        double a = lo, b = hi;
        for (int it = 0; it < 200 && b - a > 1e-15; ++it) {
          const double mid = 0.5 * (a + b);
          (w(mid) < 0.0 ? b : a) = mid;
        }
        return (el + 0.5 * (a + b)) * h / mesh.length_m;
      }
      lo = hi;
    }
  }
  return -1.0;
}

double BeamStrainEnergy(const BeamMesh& mesh, const Eigen::VectorXd& q) {
  if (q.size() < mesh.coordinates()) throw std::invalid_argument("strain energy: q is shorter than the beam");
  static constexpr double kT[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                   0.8611363115940526};
  static constexpr double kW[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                   0.3478548451374538};
  const double h = mesh.element_length_m();
  double energy = 0.0;
  for (int el = 0; el < mesh.elements; ++el) {
    const Eigen::Vector4d nodal(el == 0 ? 0.0 : q(DeflectionIndex(el)), el == 0 ? 0.0 : q(SlopeIndex(el)),
                                q(DeflectionIndex(el + 1)), q(SlopeIndex(el + 1)));
    for (int g = 0; g < 4; ++g) {
      const double kappa = HermiteCurvature(0.5 * (1.0 + kT[g]), h).dot(nodal);
      energy += 0.5 * (0.5 * kW[g] * h) * mesh.bending_stiffness_Nm2 * kappa * kappa;
    }
  }
  return energy;
}

namespace {

template <class Energy>
void RefineByQuotient(const SparseMatrixd& mass, Energy strain_energy, SparseModes* modes) {
  const Eigen::Index k = modes->eigenvalues.size();
  for (Eigen::Index i = 0; i < k; ++i) {
    const Eigen::VectorXd phi = modes->vectors.col(i);
    modes->eigenvalues(i) = 2.0 * strain_energy(phi) / phi.dot(mass * phi);
  }
  std::vector<Eigen::Index> order(k);
  for (Eigen::Index i = 0; i < k; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return modes->eigenvalues(a) < modes->eigenvalues(b); });
  const Eigen::VectorXd values = modes->eigenvalues;
  const Eigen::MatrixXd vectors = modes->vectors;
  for (Eigen::Index i = 0; i < k; ++i) {
    modes->eigenvalues(i) = values(order[i]);
    modes->vectors.col(i) = vectors.col(order[i]);
  }
}

}  // namespace

void RefineEigenvaluesByEnergy(const FeSystem& s, SparseModes* modes) {
  const double lambda3 = s.stiffness.coeff(s.gimbal(), s.gimbal());
  const double lambda4 = s.stiffness.coeff(s.dish(), s.dish());
  RefineByQuotient(s.mass, [&](const Eigen::VectorXd& phi) {
    return BeamStrainEnergy(s.mesh, phi) + 0.5 * lambda3 * phi(s.gimbal()) * phi(s.gimbal()) +
           0.5 * lambda4 * phi(s.dish()) * phi(s.dish());
  }, modes);
}

void RefineEigenvaluesByEnergy(const BeamMesh& mesh, const SparseMatrixd& mass, SparseModes* modes) {
  RefineByQuotient(mass, [&](const Eigen::VectorXd& phi) { return BeamStrainEnergy(mesh, phi); }, modes);
}

FeCantileverModes SolveFeCantilever(const CantileverBeam& beam, int elements, int modes) {
  const BeamMatrices b = AssembleCantilever(beam, elements);
  SparseModesOptions options;
  options.modes = modes;
  FeCantileverModes out;
  out.modes = LowestModes(b.stiffness, b.mass, options);
  if (!out.modes.success())
    throw std::runtime_error(std::string("FE cantilever: the eigen-solution ended with ") +
                             ToString(out.modes.termination));
  BeamMesh mesh;
  mesh.length_m = beam.length_m;
  mesh.bending_stiffness_Nm2 = beam.bending_stiffness_Nm2;
  mesh.mass_per_length_kg_per_m = beam.mass_per_length_kg_per_m;
  mesh.elements = elements;
  RefineEigenvaluesByEnergy(mesh, b.mass, &out.modes);
  for (int i = 0; i < modes; ++i) out.omega_rad_s.push_back(std::sqrt(std::max(0.0, out.modes.eigenvalues(i))));
  if (modes >= 2) {
    out.crossover_x_over_L = CrossoverOfShape(mesh, out.modes.vectors.col(1));
  }
  return out;
}

FeModalModel FeModalModel::Truncated(int r) const {
  if (r < 1 || r > modes()) throw std::invalid_argument("modal model: truncation outside 1..modes");
  FeModalModel t;
  t.omega2 = omega2.head(r);
  t.damping = damping.topLeftCorner(r, r);
  t.input = input.head(r);
  t.sensors = sensors.leftCols(r);
  return t;
}

FeModalModel ReduceToModes(const FeSystem& s, const Eigen::VectorXd& omega2, const Eigen::MatrixXd& shapes,
                           const Eigen::MatrixXd& sensors) {
  if (shapes.rows() != s.size() || sensors.cols() != s.size() || sensors.rows() != 4 ||
      omega2.size() != shapes.cols())
    throw std::invalid_argument("modal reduction: sizes do not match the system");
  FeModalModel m;
  m.omega2 = omega2;
  m.damping = shapes.transpose() * (s.damping * shapes);
  m.input = shapes.transpose() * s.input;
  m.sensors = sensors * shapes;
  return m;
}

void AddModalDamping(double zeta, FeModalModel* m) {
  if (!(zeta >= 0.0 && zeta < 1.0)) throw std::invalid_argument("modal damping: the ratio must be in [0, 1)");
  for (int i = 0; i < m->modes(); ++i) m->damping(i, i) += 2.0 * zeta * std::sqrt(std::max(0.0, m->omega2(i)));
}

Eigen::MatrixXd ModalStateMatrix(const FeModalModel& m, const Vector8d* gains_si) {
  const int r = m.modes();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * r, 2 * r);
  a.topRightCorner(r, r).setIdentity();
  a.bottomLeftCorner(r, r).diagonal() = -m.omega2;
  a.bottomRightCorner(r, r) = -m.damping;
  if (gains_si) {
    const Eigen::Vector4d kd = gains_si->head<4>(), kv = gains_si->tail<4>();
    a.bottomLeftCorner(r, r) -= m.input * (kd.transpose() * m.sensors);
    a.bottomRightCorner(r, r) -= m.input * (kv.transpose() * m.sensors);
  }
  return a;
}

StateSpaceSystem FeModalSystem(const FeModalModel& m) {
  const int r = m.modes();
  StateSpaceSystem g;
  g.a = ModalStateMatrix(m, nullptr);
  g.b = Eigen::MatrixXd::Zero(2 * r, 1);
  g.b.bottomRows(r) = m.input;
  g.c = Eigen::MatrixXd::Zero(8, 2 * r);
  g.c.topLeftCorner(4, r) = m.sensors;
  g.c.bottomRightCorner(4, r) = m.sensors;
  g.d = Eigen::MatrixXd::Zero(8, 1);
  for (int i = 1; i <= r; ++i) g.states.push_back(std::string("eta").append(std::to_string(i)));
  for (int i = 1; i <= r; ++i) g.states.push_back(std::string("eta").append(std::to_string(i)).append("_rate"));
  g.inputs = {kMotorTorqueName};
  g.outputs = DesignStateNames();
  return g;
}

Eigen::VectorXcd SortByModulus(const Eigen::VectorXcd& v) {
  std::vector<std::complex<double>> sorted(v.data(), v.data() + v.size());
  std::sort(sorted.begin(), sorted.end(), [](const auto& x, const auto& y) {
    const double ax = std::abs(x), ay = std::abs(y);
    if (std::abs(ax - ay) > 1e-12 * std::max(1.0, std::max(ax, ay))) return ax < ay;
    return x.imag() < y.imag();
  });
  Eigen::VectorXcd out(v.size());
  for (size_t i = 0; i < sorted.size(); ++i) out(static_cast<Eigen::Index>(i)) = sorted[i];
  return out;
}

Eigen::VectorXcd EigenvaluesByModulus(const Eigen::MatrixXd& a) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  if (es.info() != Eigen::Success) throw std::runtime_error("eigenvalues: the QR iteration did not converge");
  return SortByModulus(es.eigenvalues());
}

}  // namespace antenna
