// Sections 3.2-3.3: the 4-DOF model, its two variants and their mass matrices.

#include "model/antenna_model.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

namespace antenna {
namespace {

// Independent routes to one matrix differ by rounding only.
constexpr double kRoundoff = 1e-12;

std::vector<Eigen::Vector4d> RandomConfigurations(int count) {
  std::mt19937 rng(9203);
  std::uniform_real_distribution<double> small(-0.05, 0.05), large(-M_PI, M_PI);
  std::vector<Eigen::Vector4d> qs;
  for (int i = 0; i < count; ++i) qs.emplace_back(small(rng), small(rng), large(rng), small(rng));
  return qs;
}

double RelativeDifference(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  return (a - b).norm() / b.norm();
}

// T = 1/2 sum m |v|^2 straight from the velocity expressions: the links by
// 3-point Gauss-Legendre quadrature (exact for the quadratic integrand),
// the point masses directly. Nothing here uses the library's Jacobians.
double KineticEnergyByQuadrature(const SystemParameters& p, const ModelGeometry<double>& g,
                                 const Eigen::Vector4d& q, const Eigen::Vector4d& qd) {
  const BodyVelocities<double> v = ConsistentVelocities(g, q, qd);
  const double nodes[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double weights[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  auto link = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double len) {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double z = 0.5 * len * (nodes[i] + 1.0);
      sum += weights[i] * 0.5 * len * (a + z * b).squaredNorm();
    }
    return 0.5 * p.mast.mass_per_length_kg_per_m * sum;
  };
  return link(v.link1_start, v.link1_per_length, g.link1_length_m) +
         link(v.link2_start, v.link2_per_length, g.link2_length_m) +
         0.5 * p.mast.tip_mass_kg * v.gimbal_mass.squaredNorm() +
         0.5 * p.antenna.boom_mass_kg * v.boom_mass.squaredNorm() +
         0.5 * p.antenna.dish_mass_kg * v.dish_mass.squaredNorm();
}

TEST(AntennaModel, ConsistentMassMatrixEqualsTheCoefficientForm) {
  const SystemParameters p;
  const AntennaModel model(p, ModelVariant::kConsistent);
  const KineticEnergyCoefficients c = CorrectedCoefficients(p);
  for (const Eigen::Vector4d& q : RandomConfigurations(50)) {
    EXPECT_LT(RelativeDifference(model.MassMatrix(q), MassMatrixFromCoefficients(c, q)), kRoundoff)
        << "q = " << q.transpose();
  }
}

TEST(AntennaModel, ConsistentMassMatrixIsTheHessianOfTheKineticEnergy) {
  const SystemParameters p;
  const AntennaModel model(p, ModelVariant::kConsistent);
  const ModelGeometry<double> g{model.link1_length_m(), model.link2_length_m(),
                                p.mast.tip_offset_m, p.antenna.boom_length_m,
                                p.antenna.dish_arm_length_m};
  for (const Eigen::Vector4d& q : RandomConfigurations(20)) {
    // T is quadratic in q': M_ij = T(e_i + e_j) - T(e_i) - T(e_j), M_ii = 2 T(e_i).
    Eigen::Matrix4d hessian;
    auto t = [&](const Eigen::Vector4d& qd) { return KineticEnergyByQuadrature(p, g, q, qd); };
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        const Eigen::Vector4d ei = Eigen::Vector4d::Unit(i), ej = Eigen::Vector4d::Unit(j);
        hessian(i, j) = i == j ? 2 * t(ei) : t(ei + ej) - t(ei) - t(ej);
      }
    }
    EXPECT_LT(RelativeDifference(model.MassMatrix(q), hessian), 1e-10) << "q = " << q.transpose();
  }
}

TEST(AntennaModel, MassMatricesAreSymmetricPositiveDefinite) {
  for (ModelVariant v : {ModelVariant::kReport1992, ModelVariant::kConsistent}) {
    const AntennaModel model(SystemParameters{}, v);
    for (const Eigen::Vector4d& q : RandomConfigurations(50)) {
      const Eigen::Matrix4d m = model.MassMatrix(q);
      EXPECT_LT((m - m.transpose()).norm(), kRoundoff * m.norm());
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(m);
      EXPECT_GT(es.eigenvalues().minCoeff(), 0.0) << ToString(v) << " q = " << q.transpose();
    }
  }
}

TEST(AntennaModel, ListingDiffersFromTheDerivationInExactlyThreeCoefficients) {
  SystemParameters p;
  // Give the listing the consistent L1, L2 so that only the slips remain.
  const double r = p.mast.length_ratio, l = p.mast.length_m;
  p.mast.listing_link1_length_m = r * l / (r + 1);
  p.mast.listing_link2_length_m = l / (r + 1);
  const KineticEnergyCoefficients listing = ListingCoefficients(p);
  const KineticEnergyCoefficients derived = CorrectedCoefficients(p);
  for (int k = 1; k <= 18; ++k) {
    if (k == 2 || k == 7 || k == 13) {
      EXPECT_GT(std::abs(listing.c[k] - derived.c[k]), 1e-6 * std::abs(derived.c[k])) << "C" << k;
    } else {
      EXPECT_NEAR(listing.c[k], derived.c[k], kRoundoff * std::abs(derived.c[k])) << "C" << k;
    }
  }
  // C7's mast part vanishes in the listing (R never set): only M3, M4 remain.
  const double ml3 = listing.normalization_kgm2;
  EXPECT_NEAR(listing.c[7],
              (p.antenna.boom_mass_kg + p.antenna.dish_mass_kg) * *p.mast.listing_link1_length_m *
                  *p.mast.listing_link2_length_m / ml3,
              kRoundoff);
}

TEST(AntennaModel, ReportVariantUsesTheListingsLinkLengths) {
  const AntennaModel report(SystemParameters{}, ModelVariant::kReport1992);
  EXPECT_DOUBLE_EQ(report.link1_length_m(), 46.575);
  EXPECT_DOUBLE_EQ(report.link2_length_m(), 14.118);
  const AntennaModel consistent(SystemParameters{}, ModelVariant::kConsistent);
  EXPECT_NEAR(consistent.link1_length_m(), 46.368, 1e-3);  // R L/(R+1)
  EXPECT_NEAR(consistent.link2_length_m(), 14.325, 1e-3);  // L/(R+1)
  // m L^3 = 3.5617e6 kg m^2 (errata, gains).
  EXPECT_NEAR(report.normalization_kgm2(), 3.5617e6, 1e2);
}

TEST(AntennaModel, MotorInputDoesNoWorkOnARigidRotationOnlyInTheConsistentVariant) {
  // A rigid rotation of the whole structure: th1, th2 (absolute) turn by the
  // same angle; th3, th4 are relative and stay.
  const Eigen::Vector4d rigid(1, 1, 0, 0);
  const AntennaModel consistent(SystemParameters{}, ModelVariant::kConsistent);
  const AntennaModel report(SystemParameters{}, ModelVariant::kReport1992);
  EXPECT_EQ(consistent.MotorInputVector().dot(rigid), 0.0);
  EXPECT_EQ(report.MotorInputVector().dot(rigid), -1.0);  // (3.21): the errata's slip
  EXPECT_EQ(report.MotorInputVector(), Eigen::Vector4d(0, -1, 1, 0));
  EXPECT_EQ(consistent.MotorInputVector(), Eigen::Vector4d(0, 0, 1, 0));
}

TEST(AntennaModel, StiffnessIsTheHessianOfThePotentialEnergy) {
  SystemParameters p;
  p.gimbal.stiffness_Nm_per_rad = 7.1442e4;
  const AntennaModel model(p, ModelVariant::kConsistent);
  const double rest = M_PI / 2;
  const Eigen::Vector4d q0(1e-4, -2e-4, rest + 3e-4, 5e-5);
  const double h = 1e-3;
  Eigen::Matrix4d hessian;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const Eigen::Vector4d ei = h * Eigen::Vector4d::Unit(i), ej = h * Eigen::Vector4d::Unit(j);
      hessian(i, j) = (model.PotentialEnergy(q0 + ei + ej, rest) -
                       model.PotentialEnergy(q0 + ei - ej, rest) -
                       model.PotentialEnergy(q0 - ei + ej, rest) +
                       model.PotentialEnergy(q0 - ei - ej, rest)) /
                      (4 * h * h);
    }
  }
  // V is quadratic: the central difference is exact up to rounding of V/h^2.
  EXPECT_LT(RelativeDifference(model.StiffnessMatrix(), hessian), 1e-7);
  // (4.16): K = [[l1 + l2, -l2, 0, 0], [-l2, l2, 0, 0], [0, 0, l3, 0], [0, 0, 0, l4]].
  Eigen::Matrix4d expected = Eigen::Matrix4d::Zero();
  const double l1 = p.mast.base_stiffness_Nm_per_rad, l2 = p.mast.joint_stiffness_Nm_per_rad;
  expected.topLeftCorner<2, 2>() << l1 + l2, -l2, -l2, l2;
  expected(2, 2) = p.gimbal.stiffness_Nm_per_rad;
  expected(3, 3) = p.antenna.dish_stiffness_Nm_per_rad;
  EXPECT_EQ(model.StiffnessMatrix(), expected);
  EXPECT_DOUBLE_EQ(model.PotentialEnergy(Eigen::Vector4d(0, 0, rest, 0), rest), 0.0);
}

TEST(AntennaModel, InvalidParametersAreRejected) {
  SystemParameters p;
  p.antenna.dish_mass_kg = -1.0;
  std::string error;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_NE(error.find("antenna.dish_mass_kg"), std::string::npos);
  EXPECT_THROW(AntennaModel(p, ModelVariant::kConsistent), std::invalid_argument);
  SystemParameters q;
  q.mast.listing_link1_length_m = 46.0;
  q.mast.listing_link2_length_m = 14.0;
  EXPECT_THROW(AntennaModel(q, ModelVariant::kConsistent), std::invalid_argument);
  EXPECT_NO_THROW(AntennaModel(q, ModelVariant::kReport1992));
}

}  // namespace
}  // namespace antenna
