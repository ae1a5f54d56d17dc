// design/model.md attributes the gap between the report's open-loop
// frequencies and the consistent model's to the listings' slips, one at a
// time. That table is this code's output: the test recomputes it as a
// regression pin, so the document cannot drift from the code. Beside the
// pin, independent checks: the first row against the report's own printed
// natural frequencies (its table in 4.4.2, an independent program), every row
// by a second eigenvalue route (the symmetric-definite K phi = w^2 M phi
// instead of the first-order modal analysis), and the last row against the
// consistent variant's velocity form (coefficient form vs velocity form).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "jobs/modes_job.h"
#include "linear/eigen_analysis.h"
#include "model/antenna_model.h"

namespace antenna {
namespace {

// design/model.md prints these frequencies to 4 decimals.
constexpr double kPrintedTolerance = 5e-5;

// The undamped frequencies of M(q0) from k and K by the generalized
// symmetric-definite eigensolver: w = sqrt(max(0, eig(K, M))).
std::vector<double> FrequenciesFromTheSymmetricPencil(const KineticEnergyCoefficients& k, const SystemParameters& p) {
  const Eigen::Matrix4d mass = MassMatrixFromCoefficients(k, Eigen::Vector4d(0, 0, M_PI / 2, 0));
  const Eigen::Matrix4d stiffness = AntennaModel(p, ModelVariant::kConsistent).StiffnessMatrix();
  const Eigen::Vector4d w2 = Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix4d>(stiffness, mass).eigenvalues();
  std::vector<double> w;
  for (int i = 0; i < 4; ++i) w.push_back(std::sqrt(std::max(0.0, w2(i))));
  return w;
}

std::vector<double> Frequencies(const KineticEnergyCoefficients& k, const SystemParameters& p) {
  LinearizedSystem lin;
  lin.mass = MassMatrixFromCoefficients(k, Eigen::Vector4d(0, 0, M_PI / 2, 0));
  const AntennaModel model(p, ModelVariant::kConsistent);
  lin.stiffness = model.StiffnessMatrix();
  lin.damping = model.DampingMatrix();
  lin.input = model.MotorInputVector();
  std::vector<double> w;
  for (const Mode& m : AnalyzeModes(lin.FirstOrderA(), lin.FirstOrderB()).modes)
    w.push_back(m.omega_rad_s);
  return w;
}

// The row by both routes (the damping is 0 in both cases: the pencil's
// undamped frequencies are the modes'). A rigid mode's sqrt(max(0, w^2))
// is sqrt of rounding (~1e-6 rad/s), inside the printed tolerance.
void ExpectFrequencies(const std::vector<double>& w, const std::vector<double>& doc, const char* row,
                       const std::vector<double>& second_route) {
  ASSERT_EQ(w.size(), doc.size());
  ASSERT_EQ(second_route.size(), doc.size());
  for (size_t i = 0; i < w.size(); ++i) {
    EXPECT_NEAR(w[i], doc[i], kPrintedTolerance) << row;
    EXPECT_NEAR(second_route[i], doc[i], kPrintedTolerance) << row << " (K, M pencil)";
  }
}

// The report's table of natural frequencies (4.4.2), cases 1 and 2, damping
// 0: printed to 4 decimals, 12.075 to 3. The listing row of design/model.md
// must reproduce them: an independent program's output, not this code's.
TEST(ErrataEffects, TheListingRowIsTheReportsPrintedFrequencies) {
  for (double lambda3 : {0.0, 7.1442e4}) {
    SystemParameters p;
    p.gimbal.stiffness_Nm_per_rad = lambda3;
    const std::vector<double> w = Frequencies(ListingCoefficients(p), p);
    const std::vector<double> printed = lambda3 == 0.0 ? std::vector<double>{0.0000, 0.4903, 1.4172, 9.9362}
                                                       : std::vector<double>{0.3979, 0.8120, 1.4803, 12.075};
    const std::vector<double> half_digit = lambda3 == 0.0 ? std::vector<double>{5e-5, 5e-5, 5e-5, 5e-5}
                                                          : std::vector<double>{5e-5, 5e-5, 5e-5, 5e-4};
    ASSERT_EQ(w.size(), 4u);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(w[i], printed[i], half_digit[i]) << "lambda3 " << lambda3 << " mode " << i + 1;
  }
}

// A regression pin of design/model.md's slip-by-slip table (the values are
// this code's, printed to 4 decimals), each row also by the second route.
TEST(ErrataEffects, SlipBySlipTableOfDesignModelMdIsARegressionPin) {
  for (double lambda3 : {0.0, 7.1442e4}) {
    SystemParameters p;
    p.gimbal.stiffness_Nm_per_rad = lambda3;
    const bool free = lambda3 == 0.0;
    const KineticEnergyCoefficients listing = ListingCoefficients(p);
    SystemParameters from_r = p;
    const double r = p.mast.length_ratio, l = p.mast.length_m;
    from_r.mast.listing_link1_length_m = r * l / (r + 1);
    from_r.mast.listing_link2_length_m = l / (r + 1);
    const KineticEnergyCoefficients corrected = CorrectedCoefficients(p);
    KineticEnergyCoefficients k = ListingCoefficients(from_r);

    ExpectFrequencies(Frequencies(listing, p),
                      free ? std::vector<double>{0, 0.4903, 1.4172, 9.9362}
                           : std::vector<double>{0.3979, 0.8120, 1.4803, 12.0754},
                      "listing", FrequenciesFromTheSymmetricPencil(listing, p));
    ExpectFrequencies(Frequencies(k, p),
                      free ? std::vector<double>{0, 0.4903, 1.4174, 9.9348}
                           : std::vector<double>{0.3976, 0.8129, 1.4797, 12.0732},
                      "L1, L2 from R", FrequenciesFromTheSymmetricPencil(k, p));
    k.c[2] = corrected.c[2];
    ExpectFrequencies(Frequencies(k, p),
                      free ? std::vector<double>{0, 1.0153, 3.8279, 10.0350}
                           : std::vector<double>{0.4971, 1.3283, 3.9921, 12.3736},
                      "+ C2", FrequenciesFromTheSymmetricPencil(k, p));
    k.c[7] = corrected.c[7];
    ExpectFrequencies(Frequencies(k, p),
                      free ? std::vector<double>{0, 0.8799, 6.5898, 9.9320}
                           : std::vector<double>{0.4849, 1.2150, 6.7359, 12.1358},
                      "+ C7", FrequenciesFromTheSymmetricPencil(k, p));
    k.c[13] = corrected.c[13];
    const std::vector<double> all_fixed = Frequencies(k, p);
    ExpectFrequencies(all_fixed,
                      free ? std::vector<double>{0, 0.8829, 6.8305, 10.2326}
                           : std::vector<double>{0.4847, 1.2174, 6.8611, 12.7477},
                      "+ C13", FrequenciesFromTheSymmetricPencil(k, p));
    // Independent route: the consistent variant's own job (velocity form).
    const ModesJobResult consistent =
        RunModesJob(AntennaModel(p, ModelVariant::kConsistent), M_PI / 2);
    for (size_t i = 0; i < all_fixed.size(); ++i) {
      EXPECT_NEAR(consistent.analysis.modes[i].omega_rad_s, all_fixed[i], 1e-9);
    }
  }
}

}  // namespace
}  // namespace antenna
