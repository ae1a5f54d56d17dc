// Section 4.2: the linearized system at a constant pitch angle.

#include "linear/linearization.h"

#include <gtest/gtest.h>

namespace antenna {
namespace {

TEST(Linearization, ReportMassMatrixAtNinetyDegreesIsTheListingsEigenMatrix) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kReport1992);
  const LinearizedSystem lin = Linearize(model, M_PI / 2);
  const auto& c = model.listing_coefficients().c;
  // (4.15) as the listing EIGEN builds it (sin = 1).
  Eigen::Matrix4d m;
  m << 2 * c[1], c[7] + c[8] + c[9], c[10] + c[11], c[12],  //
      c[7] + c[8] + c[9], 2 * (c[2] + c[3] + c[4]), c[13] + c[14] + c[15], c[16] + c[17],  //
      c[10] + c[11], c[13] + c[14] + c[15], 2 * c[5], c[18],  //
      c[12], c[16] + c[17], c[18], 2 * c[6];
  m *= model.normalization_kgm2();
  EXPECT_LT((lin.mass - m).norm(), 1e-12 * m.norm());
}

TEST(Linearization, FirstOrderFormHasTheBlocksOf4_20) {
  SystemParameters p;
  p.gimbal.damping_Nms_per_rad = 2.0e3;
  p.gimbal.stiffness_Nm_per_rad = 1.0e4;
  const LinearizedSystem lin = Linearize(AntennaModel(p, ModelVariant::kConsistent), M_PI / 2);
  const Eigen::Matrix<double, 8, 8> a = lin.FirstOrderA(), b = lin.FirstOrderB();
  const Eigen::Matrix4d zero = Eigen::Matrix4d::Zero();
  EXPECT_TRUE((a.topLeftCorner<4, 4>() == lin.mass));
  EXPECT_TRUE((a.bottomRightCorner<4, 4>() == lin.mass));
  EXPECT_TRUE((a.topRightCorner<4, 4>() == zero));
  EXPECT_TRUE((b.topLeftCorner<4, 4>() == zero));
  EXPECT_TRUE((b.topRightCorner<4, 4>() == lin.mass));
  EXPECT_TRUE((b.bottomLeftCorner<4, 4>() == -lin.stiffness));
  EXPECT_TRUE((b.bottomRightCorner<4, 4>() == -lin.damping));
  EXPECT_EQ(lin.damping(2, 2), 2.0e3);
  EXPECT_TRUE((lin.FirstOrderInput().tail<4>() == Eigen::Vector4d(0, 0, 1, 0)));
}

TEST(Linearization, MassMatrixDependsOnThePitchAngle) {
  const AntennaModel model(SystemParameters{}, ModelVariant::kConsistent);
  const LinearizedSystem at90 = Linearize(model, M_PI / 2), at0 = Linearize(model, 0.0);
  // At alpha = 0 the antenna hangs along the mast: no sin coupling with th1.
  EXPECT_NEAR(at0.mass(0, 2), 0.0, 1e-9);
  EXPECT_GT(at90.mass(0, 2), 1e3);
}

TEST(Linearization, IndefiniteMassMatrixIsAnError) {
  // The listing's C13 slip (M3 L23 for M3 L23^2) makes the report-1992 mass
  // matrix indefinite for a short, heavy boom.
  SystemParameters p;
  p.antenna.boom_length_m = 0.01;
  p.antenna.boom_mass_kg = 1.0e6;
  EXPECT_THROW(Linearize(AntennaModel(p, ModelVariant::kReport1992), M_PI / 2),
               std::invalid_argument);
  EXPECT_NO_THROW(Linearize(AntennaModel(p, ModelVariant::kConsistent), M_PI / 2));
}

}  // namespace
}  // namespace antenna
