#include "dynamics/mass_matrix_series.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>
#include <stdexcept>

namespace antenna {
namespace {

struct Candidate {
  Eigen::Vector4d frequency;
  bool sine;
  const char* angle;
};

// The first and second harmonics of Phi = th2 + th3 and Psi = Phi + th4 and
// their sum and difference, as sine and cosine.
std::vector<Candidate> Candidates() {
  const Eigen::Vector4d phi(0, 1, 1, 0), psi(0, 1, 1, 1);
  const std::vector<std::pair<Eigen::Vector4d, const char*>> angles = {
      {phi, "Phi"}, {psi, "Psi"}, {psi - phi, "Psi-Phi"},
      {2 * phi, "2Phi"}, {2 * psi, "2Psi"}, {phi + psi, "Phi+Psi"}};
  std::vector<Candidate> c;
  for (const auto& [a, name] : angles) {
    c.push_back({a, true, name});
    c.push_back({a, false, name});
  }
  return c;
}

double Basis(const Candidate& c, const Eigen::Vector4d& q) {
  const double s = c.frequency.dot(q);
  return c.sine ? std::sin(s) : std::cos(s);
}

double MaxAbs(const Eigen::Matrix4d& m) { return m.cwiseAbs().maxCoeff(); }

// Least-squares coefficients of the 10 independent entries of M on
// {1, candidates...} over the sample points.
std::vector<Eigen::Matrix4d> Fit(const std::vector<Candidate>& basis,
                                 const std::vector<Eigen::Vector4d>& points,
                                 const std::vector<Eigen::Matrix4d>& values) {
  const int n = static_cast<int>(basis.size()) + 1, m = static_cast<int>(points.size());
  Eigen::MatrixXd a(m, n);
  Eigen::MatrixXd b(m, 10);
  for (int i = 0; i < m; ++i) {
    a(i, 0) = 1.0;
    for (int j = 1; j < n; ++j) a(i, j) = Basis(basis[j - 1], points[i]);
    int col = 0;
    for (int r = 0; r < 4; ++r)
      for (int s = r; s < 4; ++s) b(i, col++) = values[i](r, s);
  }
  const Eigen::MatrixXd x = a.colPivHouseholderQr().solve(b);
  std::vector<Eigen::Matrix4d> out(n);
  for (int j = 0; j < n; ++j) {
    int col = 0;
    for (int r = 0; r < 4; ++r)
      for (int s = r; s < 4; ++s) {
        out[j](r, s) = out[j](s, r) = x(j, col++);
      }
  }
  return out;
}

}  // namespace

MassMatrixSeries::MassMatrixSeries(const AntennaModel& model) {
  // An 8 x 8 grid over (Phi, Psi): the candidates up to the second harmonic
  // are orthogonal on it. th1 takes several values: M must not depend on it.
  std::vector<Eigen::Vector4d> points;
  std::vector<Eigen::Matrix4d> values;
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      const double phi = 2 * pi * i / 8 + 0.1, psi = 2 * pi * j / 8 + 0.3;
      const double th2 = 0.25 * phi;  // Phi = th2 + th3, any split
      const Eigen::Vector4d q(0.7 * (i - j), th2, phi - th2, psi - phi);
      points.push_back(q);
      values.push_back(model.MassMatrix(q));
    }
  }
  std::vector<Candidate> basis = Candidates();
  std::vector<Eigen::Matrix4d> coef = Fit(basis, points, values);
  const double scale = MaxAbs(coef[0]);
  // Keep the terms above rounding (a physical term of this model is at
  // least 1e-8 of |A_0|; rounding of an absent one is about 1e-16), refit.
  std::vector<Candidate> kept;
  for (size_t t = 0; t < basis.size(); ++t)
    if (MaxAbs(coef[t + 1]) > 1e-12 * scale) kept.push_back(basis[t]);
  coef = Fit(kept, points, values);
  constant_ = coef[0];
  for (size_t t = 0; t < kept.size(); ++t)
    terms_.push_back({coef[t + 1], kept[t].frequency, kept[t].sine, kept[t].angle});

  // The check, off the grid and in all four coordinates.
  unsigned long long state = 0x9e3779b97f4a7c15ull;
  auto uniform = [&state]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int k = 0; k < 24; ++k) {
    Eigen::Vector4d q;
    for (int i = 0; i < 4; ++i) q(i) = (2 * uniform() - 1) * pi;
    const Eigen::Matrix4d exact = model.MassMatrix(q);
    const double err = MaxAbs(Mass(q) - exact) / MaxAbs(exact);
    representation_error_ = std::max(representation_error_, err);
  }
  if (!(representation_error_ <= kRepresentationTolerance)) {
    throw std::runtime_error(
        "MassMatrixSeries: M(q) is not a trigonometric polynomial in Phi and Psi up to the "
        "second harmonic (relative error " + std::to_string(representation_error_) + ")");
  }
}

Eigen::Matrix4d MassMatrixSeries::Mass(const Eigen::Vector4d& q) const {
  Eigen::Matrix4d m = constant_;
  for (const Term& t : terms_) {
    const double s = t.frequency.dot(q);
    m += (t.sine ? std::sin(s) : std::cos(s)) * t.coefficient;
  }
  return m;
}

LagrangeTerms MassMatrixSeries::Terms(const Eigen::Vector4d& q, const Eigen::Vector4d& qd) const {
  // h = sum_t f_t'(s_t) (a_t . q') A_t q' - 1/2 sum_t f_t'(s_t) (q'^T A_t q') a_t
  LagrangeTerms out;
  out.mass = constant_;
  Eigen::Vector4d h = Eigen::Vector4d::Zero();
  for (const Term& t : terms_) {
    const double s = t.frequency.dot(q);
    const double sn = std::sin(s), cs = std::cos(s);
    const double f = t.sine ? sn : cs, fp = t.sine ? cs : -sn;
    out.mass += f * t.coefficient;
    const Eigen::Vector4d aq = t.coefficient * qd;
    h += (fp * t.frequency.dot(qd)) * aq - (0.5 * fp * qd.dot(aq)) * t.frequency;
  }
  out.velocity_terms = h;
  return out;
}

bool SolveSymmetricPositiveDefinite4(const Eigen::Matrix4d& m, const Eigen::Vector4d& b,
                                     Eigen::Vector4d* x) {
  const double d0 = m(0, 0);
  if (!(d0 > 0.0)) return false;
  const double l00 = std::sqrt(d0), i0 = 1.0 / l00;
  const double l10 = m(1, 0) * i0, l20 = m(2, 0) * i0, l30 = m(3, 0) * i0;
  const double d1 = m(1, 1) - l10 * l10;
  if (!(d1 > 0.0)) return false;
  const double i1 = 1.0 / std::sqrt(d1);
  const double l21 = (m(2, 1) - l20 * l10) * i1, l31 = (m(3, 1) - l30 * l10) * i1;
  const double d2 = m(2, 2) - l20 * l20 - l21 * l21;
  if (!(d2 > 0.0)) return false;
  const double i2 = 1.0 / std::sqrt(d2);
  const double l32 = (m(3, 2) - l30 * l20 - l31 * l21) * i2;
  const double d3 = m(3, 3) - l30 * l30 - l31 * l31 - l32 * l32;
  if (!(d3 > 0.0)) return false;
  const double i3 = 1.0 / std::sqrt(d3);
  // L y = b, then L^T x = y.
  const double y0 = b(0) * i0;
  const double y1 = (b(1) - l10 * y0) * i1;
  const double y2 = (b(2) - l20 * y0 - l21 * y1) * i2;
  const double y3 = (b(3) - l30 * y0 - l31 * y1 - l32 * y2) * i3;
  const double x3 = y3 * i3;
  const double x2 = (y2 - l32 * x3) * i2;
  const double x1 = (y1 - l21 * x2 - l31 * x3) * i1;
  const double x0 = (y0 - l10 * x1 - l20 * x2 - l30 * x3) * i0;
  *x = Eigen::Vector4d(x0, x1, x2, x3);
  return true;
}

Eigen::Vector4d SeriesAccelerations(const AntennaModel& model, const MassMatrixSeries& series,
                                    const Eigen::Vector4d& q, const Eigen::Vector4d& qd,
                                    double torque_Nm, double gimbal_rest_rad) {
  const LagrangeTerms terms = series.Terms(q, qd);
  const Eigen::Vector4d rhs = model.MotorInputVector() * torque_Nm - terms.velocity_terms -
                              model.PotentialGradient(q, gimbal_rest_rad) -
                              model.DampingMatrix() * qd;
  Eigen::Vector4d qdd;
  if (!SolveSymmetricPositiveDefinite4(terms.mass, rhs, &qdd)) {
    throw std::runtime_error("the mass matrix is not positive definite along the trajectory");
  }
  return qdd;
}

}  // namespace antenna
