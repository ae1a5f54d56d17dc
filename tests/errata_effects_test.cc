// design/model.md attributes the gap between the report's open-loop
// frequencies and the consistent model's to the listings' slips, one at a
// time. This test recomputes that table, so the document cannot drift from
// the code; the last row is also an independent route to the consistent
// variant (coefficient form vs velocity form).

#include <gtest/gtest.h>

#include "jobs/modes_job.h"
#include "linear/eigen_analysis.h"
#include "model/antenna_model.h"

namespace antenna {
namespace {

// design/model.md prints these frequencies to 4 decimals.
constexpr double kPrintedTolerance = 5e-5;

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

void ExpectFrequencies(const std::vector<double>& w, const std::vector<double>& doc,
                       const char* row) {
  ASSERT_EQ(w.size(), doc.size());
  for (size_t i = 0; i < w.size(); ++i) EXPECT_NEAR(w[i], doc[i], kPrintedTolerance) << row;
}

TEST(ErrataEffects, SlipBySlipTableOfDesignModelMd) {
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
                      "listing");
    ExpectFrequencies(Frequencies(k, p),
                      free ? std::vector<double>{0, 0.4903, 1.4174, 9.9348}
                           : std::vector<double>{0.3976, 0.8129, 1.4797, 12.0732},
                      "L1, L2 from R");
    k.c[2] = corrected.c[2];
    ExpectFrequencies(Frequencies(k, p),
                      free ? std::vector<double>{0, 1.0153, 3.8279, 10.0350}
                           : std::vector<double>{0.4971, 1.3283, 3.9921, 12.3736},
                      "+ C2");
    k.c[7] = corrected.c[7];
    ExpectFrequencies(Frequencies(k, p),
                      free ? std::vector<double>{0, 0.8799, 6.5898, 9.9320}
                           : std::vector<double>{0.4849, 1.2150, 6.7359, 12.1358},
                      "+ C7");
    k.c[13] = corrected.c[13];
    const std::vector<double> all_fixed = Frequencies(k, p);
    ExpectFrequencies(all_fixed,
                      free ? std::vector<double>{0, 0.8829, 6.8305, 10.2326}
                           : std::vector<double>{0.4847, 1.2174, 6.8611, 12.7477},
                      "+ C13");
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
