// Robust design, first part: uncertain model sets (robust/uncertainty.h)
// and the Monte Carlo job (jobs/montecarlo_job.h).

#include "robust/uncertainty.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "drivers/run_job.h"
#include "kinds/problem.h"
#include "io/yaml_reader.h"
#include "jobs/montecarlo_job.h"
#include "robust/loop_margins.h"
#include "linear/eigen_analysis.h"
#include "linear/linearization.h"
#include "report_values.h"
#include "summary_values.h"

namespace antenna {
namespace {

UncertaintySpec Stiffness20(SamplingKind sampling, std::int64_t samples = 1000) {
  UncertaintySpec s;
  s.sampling = sampling;
  s.samples = samples;
  s.seed = 42;
  for (const char* key : {"mast.base_stiffness_Nm_per_rad", "mast.joint_stiffness_Nm_per_rad",
                          "antenna.dish_stiffness_Nm_per_rad"}) {
    s.parameters.push_back({key, DistributionKind::kUniformFactor, 0.8, 1.2});
  }
  return s;
}

// Member k is a function of (spec, k) alone: two samplers agree on every
// member, in any order of asking.
TEST(Uncertainty, MemberDependsOnlyOnItsIndex) {
  for (SamplingKind kind : {SamplingKind::kRandom, SamplingKind::kLatinHypercube}) {
    const MemberSampler a(Stiffness20(kind), SystemParameters{}), b(Stiffness20(kind), SystemParameters{});
    for (std::int64_t k = 999; k >= 0; k -= 37) EXPECT_EQ(a.Values(k), b.Values(k)) << k;
    UncertaintySpec other = Stiffness20(kind);
    other.seed = 43;
    EXPECT_NE(MemberSampler(other, SystemParameters{}).Values(5), a.Values(5)) << "the seed matters";
  }
}

// Latin hypercube: on every axis each of the N equal-probability strata
// holds exactly one member.
TEST(Uncertainty, LatinHypercubeHasOneMemberPerStratum) {
  const SystemParameters nominal;
  const UncertaintySpec spec = Stiffness20(SamplingKind::kLatinHypercube, 1000);
  const MemberSampler s(spec, nominal);
  const double nominal_values[] = {nominal.mast.base_stiffness_Nm_per_rad, nominal.mast.joint_stiffness_Nm_per_rad,
                                   nominal.antenna.dish_stiffness_Nm_per_rad};
  for (int axis = 0; axis < 3; ++axis) {
    std::set<int> strata;
    for (std::int64_t k = 0; k < 1000; ++k) {
      const double u = (s.Values(k)[axis] / nominal_values[axis] - 0.8) / 0.4;
      ASSERT_GT(u, 0.0);
      ASSERT_LT(u, 1.0);
      strata.insert(static_cast<int>(std::floor(u * 1000)));
    }
    EXPECT_EQ(strata.size(), 1000u) << "axis " << axis;
  }
}

TEST(Uncertainty, CornersAndGridTakeTheBoundsAndTheMiddle) {
  const SystemParameters nominal;
  const double k1 = nominal.mast.base_stiffness_Nm_per_rad;
  const MemberSampler corners(Stiffness20(SamplingKind::kCorners), nominal);
  ASSERT_EQ(corners.size(), 8);
  std::set<std::vector<double>> distinct;
  for (std::int64_t k = 0; k < 8; ++k) {
    const std::vector<double> v = corners.Values(k);
    EXPECT_TRUE(v[0] == 0.8 * k1 || v[0] == 1.2 * k1) << v[0];
    distinct.insert(v);
  }
  EXPECT_EQ(distinct.size(), 8u);
  UncertaintySpec grid = Stiffness20(SamplingKind::kGrid);
  grid.grid_points = 3;
  const MemberSampler g(grid, nominal);
  ASSERT_EQ(g.size(), 27);
  // Member 13 = digits (1, 1, 1): the middle of every axis, the nominal.
  EXPECT_NEAR(g.Values(13)[0], k1, 1e-9 * k1);
  EXPECT_EQ(g.Member(13).antenna.dish_mass_kg, nominal.antenna.dish_mass_kg);
}

// The truncated normal: every value inside mean +- 4 std; mean and standard
// deviation of 200,000 draws as the distribution has them (the truncation
// at 4 std lowers the deviation by 0.1 %).
TEST(Uncertainty, NormalIsTruncatedWithItsMoments) {
  UncertaintySpec s;
  s.sampling = SamplingKind::kRandom;
  s.samples = 200000;
  s.parameters.push_back({"antenna.dish_mass_kg", DistributionKind::kNormalFactor, 1.0, 0.05});
  const SystemParameters nominal;
  const MemberSampler m(s, nominal);
  double sum = 0.0, sum2 = 0.0;
  const double m4 = nominal.antenna.dish_mass_kg;
  for (std::int64_t k = 0; k < s.samples; ++k) {
    const double x = m.Values(k)[0] / m4;
    ASSERT_GE(x, 1.0 - 4 * 0.05);
    ASSERT_LE(x, 1.0 + 4 * 0.05);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / s.samples, sd = std::sqrt(sum2 / s.samples - mean * mean);
  // Standard error of the mean 0.05 / sqrt(2e5) = 1.1e-4: 5 of them.
  EXPECT_NEAR(mean, 1.0, 5.6e-4);
  // sd of the 4-sigma truncated normal is 0.99893 sigma; its sampling error ~0.16 %.
  EXPECT_NEAR(sd, 0.05 * 0.99893, 0.05 * 0.008);
}

TEST(Uncertainty, ImpossibleSpecsAreRefusedWithTheirKey) {
  const auto error_of = [](const UncertaintySpec& s) {
    std::string e;
    EXPECT_FALSE(s.IsValidFor(SystemParameters{}, &e));
    return e;
  };
  UncertaintySpec s = Stiffness20(SamplingKind::kRandom);
  s.parameters.clear();
  EXPECT_EQ(error_of(s).rfind("parameters:", 0), 0u);
  s = Stiffness20(SamplingKind::kRandom);
  s.parameters[1].a = 1.3;  // [1.3, 1.2]
  EXPECT_EQ(error_of(s), "parameters.mast.joint_stiffness_Nm_per_rad: the lower bound must be below the upper bound");
  s = Stiffness20(SamplingKind::kRandom);
  s.parameters[0] = {"antenna.dish_mass_kg", DistributionKind::kNormal, 362.0, -1.0};
  EXPECT_EQ(error_of(s), "parameters.antenna.dish_mass_kg: the standard deviation must be positive");
  s = Stiffness20(SamplingKind::kRandom, 0);
  EXPECT_EQ(error_of(s).rfind("samples:", 0), 0u);
  s = Stiffness20(SamplingKind::kCorners);
  s.parameters[0].kind = DistributionKind::kNormalFactor;
  EXPECT_NE(error_of(s).find("corners sampling needs a bounded parameter"), std::string::npos);
  s = Stiffness20(SamplingKind::kRandom);
  s.parameters[0] = {"gimbal.damping_Nms_per_rad", DistributionKind::kUniformFactor, 0.5, 2.0};
  EXPECT_NE(error_of(s).find("the nominal value is 0"), std::string::npos);
  s = Stiffness20(SamplingKind::kRandom);
  s.parameters[2].a = -0.5;  // a negative dish stiffness
  EXPECT_NE(error_of(s).find("reaches an impossible model"), std::string::npos);
  s = Stiffness20(SamplingKind::kGrid);
  s.grid_points = 101;  // 101^3 > 1e6
  EXPECT_EQ(error_of(s).rfind("grid_points: more than 1000000 members", 0), 0u);
}

MonteCarloJobInput ReportGainsOn(const UncertaintySpec& spec) {
  MonteCarloJobInput in;
  in.gains = testing_values::ReportGainVector();
  in.gain_units = GainUnits::kReport;
  in.uncertainty = spec;
  return in;
}

TEST(MonteCarlo, SameMembersWithOneAndTwoThreads) {
  MonteCarloJobInput in = ReportGainsOn(Stiffness20(SamplingKind::kLatinHypercube, 2000));
  in.threads = 1;
  const MonteCarloJobResult one = RunMonteCarloJob(SystemParameters{}, ModelVariant::kReport1992, in);
  in.threads = 2;
  const MonteCarloJobResult two = RunMonteCarloJob(SystemParameters{}, ModelVariant::kReport1992, in);
  ASSERT_EQ(one.termination, MonteCarloTermination::kCompleted);
  EXPECT_EQ(two.threads, 2);
  ASSERT_EQ(one.members.size(), two.members.size());
  for (size_t k = 0; k < one.members.size(); ++k) {
    EXPECT_EQ(one.members[k].slowest_decay_rate_per_s, two.members[k].slowest_decay_rate_per_s) << k;
    EXPECT_EQ(one.members[k].least_damping_ratio, two.members[k].least_damping_ratio) << k;
  }
  EXPECT_EQ(one.stable, two.stable);
  EXPECT_EQ(one.worst_member, two.worst_member);
}

// Each member by another route: the full eigenanalysis with vectors
// (AnalyzeModes: Hessenberg-QR on a FullPivLU solve, dynamic sizes) and the
// mode table's damping ratios, on the member's own model and plant.
TEST(MonteCarlo, MembersEqualTheFullEigenanalysis) {
  const UncertaintySpec spec = Stiffness20(SamplingKind::kRandom, 50);
  MonteCarloJobInput in = ReportGainsOn(spec);
  const MonteCarloJobResult r = RunMonteCarloJob(SystemParameters{}, ModelVariant::kConsistent, in);
  const MemberSampler sampler(spec, SystemParameters{});
  for (std::int64_t k = 0; k < 50; ++k) {
    const AntennaModel model(sampler.Member(k), ModelVariant::kConsistent);
    const LinearizedSystem lin = Linearize(model, M_PI / 2);
    const Vector8d g = r.gains_si / model.normalization_kgm2();
    const DesignPlant plant{lin, model.normalization_kgm2()};
    const ModalAnalysis a = AnalyzeModes(plant.A(), plant.ClosedLoopB(g));
    double least = 1.0;
    for (const Mode& m : a.modes)
      if (m.kind == ModeKind::kOscillatory) least = std::min(least, m.damping_ratio);
    // Two eigensolvers on the same 8x8 matrix: agreement to rounding of
    // eigenvalues of size up to 10 1/s.
    EXPECT_NEAR(r.members[k].slowest_decay_rate_per_s, -a.eigenvalues.real().maxCoeff(), 1e-9) << k;
    EXPECT_NEAR(r.members[k].least_damping_ratio, least, 1e-9) << k;
  }
}

// The number the robust-design issue starts from: the report's EIGOP gains
// on the nominal consistent model have an eigenvalue at Re lambda = +1.36
// 1/s (quoted to three digits, hence 0.005).
TEST(MonteCarlo, ReportGainsAreUnstableOnTheNominalConsistentModel) {
  const MonteCarloJobResult r = RunMonteCarloJob(SystemParameters{}, ModelVariant::kConsistent,
                                                 ReportGainsOn(Stiffness20(SamplingKind::kCorners)));
  EXPECT_TRUE(r.nominal.evaluated);
  EXPECT_FALSE(r.nominal.stable);
  EXPECT_NEAR(r.nominal.slowest_decay_rate_per_s, -1.36, 0.005);
  EXPECT_EQ(r.stable, 0) << "no corner of +-20 % stiffness saves them";
}

TEST(MonteCarlo, WilsonIntervalAndPercentilesHaveTheirTextbookValues) {
  double lo, hi;
  WilsonInterval(5, 10, &lo, &hi);  // 0.2366, 0.7634
  EXPECT_NEAR(lo, 0.23659, 1e-5);
  EXPECT_NEAR(hi, 0.76341, 1e-5);
  WilsonInterval(0, 10, &lo, &hi);  // 0, 0.2775
  EXPECT_EQ(lo, 0.0);
  EXPECT_NEAR(hi, 0.27753, 1e-5);
  WilsonInterval(10000, 10000, &lo, &hi);  // all stable: 1 - 3.84e-4 .. 1
  EXPECT_NEAR(lo, 0.999616, 1e-6);
  EXPECT_EQ(hi, 1.0);
  std::vector<double> v = {10, 9, 8, 7, 6, 5, 4, 3, 2, 1};
  const Percentiles p = PercentilesOf(&v);  // numpy.percentile(range(1, 11), q)
  EXPECT_DOUBLE_EQ(p.p50, 5.5);
  EXPECT_DOUBLE_EQ(p.p5, 1.45);
  EXPECT_DOUBLE_EQ(p.p95, 9.55);
  EXPECT_DOUBLE_EQ(p.min, 1.0);
  EXPECT_DOUBLE_EQ(p.max, 10.0);
}


DesignPlant PlantOf(ModelVariant v, const SystemParameters& p = SystemParameters{}) {
  const AntennaModel model(p, v);
  return {Linearize(model, M_PI / 2), model.normalization_kgm2()};
}

bool StableWith(const DesignPlant& plant, const Vector8d& g) {
  return ClosedLoopEigenvalues(plant, g).real().maxCoeff() < 0.0;
}

// The gain margin by another route: the closed loop with every gain scaled
// by GM (1 -+ 1e-4) is stable on one side and unstable on the other (an
// upper margin above 1, a reduction margin below 1).
TEST(LoopMargins, GainMarginIsWhereTheScaledLoopGoesUnstable) {
  const DesignPlant plant = PlantOf(ModelVariant::kReport1992);
  const Vector8d g = testing_values::ReportGainVector();
  const LoopMargins m = ComputeLoopMargins(plant, g);
  ASSERT_TRUE(m.closed_loop_stable);
  ASSERT_FALSE(m.gain_margins.empty());
  for (const auto& [w, gm] : m.gain_margins) {
    // Each crossover is a point where the scaled loop has a pole at j w:
    // 1 + gm L(j w) = 0.
    EXPECT_LT(std::abs(1.0 + gm * LoopTransfer(plant, g, w)), 1e-8) << w;
  }
  const double gm = m.gain_margin;
  ASSERT_TRUE(std::isfinite(gm));
  const bool inside_below = StableWith(plant, g * gm * (1.0 - 1e-4));
  const bool inside_above = StableWith(plant, g * gm * (1.0 + 1e-4));
  EXPECT_NE(inside_below, inside_above) << "the stability boundary at GM = " << gm;
  EXPECT_EQ(inside_below, gm > 1.0);
}

// The delay margin by another route: the input delayed by tau through 100
// all-pass sections (the delay's phase to 1e-4 up to w tau = 2); with 0.99
// tau_dm the loop is stable, with 1.01 tau_dm not.
TEST(LoopMargins, DelayMarginIsWhereTheDelayedLoopGoesUnstable) {
  const DesignPlant plant = PlantOf(ModelVariant::kReport1992);
  const Vector8d g = testing_values::ReportGainVector();
  const LoopMargins m = ComputeLoopMargins(plant, g);
  ASSERT_TRUE(std::isfinite(m.delay_margin_s));
  const Eigen::PartialPivLU<Matrix8d> a(plant.A());
  const Matrix8d f = a.solve(plant.system.FirstOrderB());
  const Vector8d d = a.solve(plant.InputColumn());
  const Vector8d k = plant.normalization_kgm2 * g;
  const auto stable_with_delay = [&](double tau) {
    // exp(-s tau) as m first-order all-pass sections (1 - s/a)/(1 + s/a),
    // a = 2m / tau: phase -2m atan(w tau / 2m), within 1e-4 of -w tau up
    // to w tau = 2 for m = 100. Section i: x_i' = -a x_i + v_i, y_i = -v_i
    // + 2a x_i, v_{i+1} = y_i; v_1 = -k . z; z' = f z + d y_m.
    constexpr int sections = 100;
    const double rate = 2.0 * sections / tau;
    const int size = 8 + sections;
    Eigen::MatrixXd cl = Eigen::MatrixXd::Zero(size, size);
    Eigen::RowVectorXd v = Eigen::RowVectorXd::Zero(size);
    v.head(8) = -k.transpose();
    for (int i = 0; i < sections; ++i) {
      cl.row(8 + i) = v;
      cl(8 + i, 8 + i) -= rate;
      Eigen::RowVectorXd y = -v;
      y(8 + i) += 2.0 * rate;
      v = y;
    }
    cl.topLeftCorner(8, 8) += f;
    cl.topRows(8) += d * v;
    return Eigen::EigenSolver<Eigen::MatrixXd>(cl, false).eigenvalues().real().maxCoeff() < 0.0;
  };
  EXPECT_TRUE(stable_with_delay(0.99 * m.delay_margin_s)) << m.delay_margin_s;
  EXPECT_FALSE(stable_with_delay(1.01 * m.delay_margin_s)) << m.delay_margin_s;
}

// Disk margins are the more cautious: the disk gain margin is inside the
// classical gain margins and the disk phase margin below the phase margin;
// the disk gain and phase margins follow from alpha as MATLAB's dm2gm has
// them (skew 0).
TEST(LoopMargins, DiskMarginsAreInsideTheClassicalOnes) {
  const DesignPlant plant = PlantOf(ModelVariant::kReport1992);
  const LoopMargins m = ComputeLoopMargins(plant, testing_values::ReportGainVector());
  ASSERT_GT(m.disk_alpha, 0.0);
  for (const auto& [w, gm] : m.gain_margins) {
    if (gm > 1.0) EXPECT_LE(m.disk_gain_margin, gm * (1 + 1e-9));
    if (gm < 1.0) EXPECT_GE(1.0 / m.disk_gain_margin, gm * (1 - 1e-9));
  }
  for (const auto& [w, pm] : m.phase_margins) EXPECT_LE(m.disk_phase_margin_deg, std::abs(pm) + 1e-9);
  EXPECT_LE(m.stability_margin, 1.0);  // |1 + L| -> 1 where L -> 0
  EXPECT_NEAR(m.disk_gain_margin, (1 + m.disk_alpha / 2) / (1 - m.disk_alpha / 2), 1e-12);
  EXPECT_NEAR(m.disk_phase_margin_deg, 2 * std::atan(m.disk_alpha / 2) * 180 / M_PI, 1e-9);
}

TEST(LoopMargins, AnUnstableLoopHasNoMargins) {
  const LoopMargins m = ComputeLoopMargins(PlantOf(ModelVariant::kConsistent), testing_values::ReportGainVector());
  EXPECT_FALSE(m.closed_loop_stable);
  EXPECT_TRUE(m.gain_margins.empty());
  EXPECT_FALSE(std::isfinite(m.gain_margin));
}

// The problem file: each bad input is one line naming file, line and key.
std::string ErrorOf(const std::string& text) {
  try {
    RunProblem(ParseProblem(text, "mc.yaml"));
  } catch (const ProblemError& e) {
    return e.what();
  }
  return "no error";
}

const char* kMonteCarlo = R"(kind: montecarlo
variant: consistent
montecarlo:
  gains: {units: report, values: [-9.0716e-3, 3.6e-3, 2e-3, -2.3008e-4, -6.406e-2, 1.9892e-2, 2.7535e-3, 1.5554e-3]}
uncertainty:
  sampling: random
  samples: 10
  parameters:
    mast:
      base_stiffness_Nm_per_rad: {factor: [0.8, 1.2]}
)";

TEST(MonteCarlo, BadInputIsOneLineAtItsKey) {
  const std::string good = kMonteCarlo;
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_EQ(ErrorOf(with("factor: [0.8, 1.2]", "factor: [1.2, 0.8]")),
            "mc.yaml:10: uncertainty.parameters.mast.base_stiffness_Nm_per_rad: the lower bound must be below the "
            "upper bound");
  EXPECT_EQ(ErrorOf(with("factor: [0.8, 1.2]", "normal: [1.8e6, -1]")),
            "mc.yaml:10: uncertainty.parameters.mast.base_stiffness_Nm_per_rad: the standard deviation must be "
            "positive");
  EXPECT_EQ(ErrorOf(with("samples: 10", "samples: 0")), "mc.yaml:7: uncertainty.samples: must be between 1 and 1000000 (found 0)");
  EXPECT_NE(ErrorOf(with("    mast:\n      base_stiffness_Nm_per_rad: {factor: [0.8, 1.2]}\n", "    {}\n"))
                .find("uncertainty.parameters: at least one uncertain parameter"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("factor: [0.8, 1.2]", "factor: [0.8, 1.2], range: [1, 2]")).find("give exactly one of"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("base_stiffness_Nm_per_rad", "base_stifness_Nm_per_rad")).find("unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("factor: [0.8, 1.2]", "factor: [-0.8, 1.2]")).find("reaches an impossible model"),
            std::string::npos);
  EXPECT_EQ(ErrorOf(with("samples: 10", "seed: -1")), "mc.yaml:7: uncertainty.seed: a seed must be a whole number in [0, 2^31 - 1], found -1");
  EXPECT_NE(ErrorOf(with("sampling: random\n  samples: 10", "sampling: grid\n  grid_points: 1")).find("grid_points"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("sampling: random", "sampling: random\n  grid_points: 3")).find("belongs to grid sampling"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("  gains:", "  threads: 1000\n  gains:")).find("montecarlo.threads: must be between 0 (all cores) and 256"),
            std::string::npos);
}

// The committed Monte Carlo problems give the values of their committed
// results (results/robust/<name>/summary.json: the stable count, the decay
// and damping statistics, the worst member, the nominal).
TEST(MonteCarlo, CommittedProblemsRun) {
  const std::filesystem::path results = std::filesystem::path(ANTENNA_SOURCE_DIR) / "results" / "robust";
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(ANTENNA_SOURCE_DIR) + "/problems/robust")) {
    if (entry.path().extension() != ".yaml" || entry.path().filename().string().rfind("mc-", 0) != 0) continue;
    const std::string name = entry.path().stem().string();
    const nlohmann::json committed = antenna::testing::CommittedSummary(results / name / "summary.json");
    // The committed results carry the stability floor they were run with
    // (1e-6 1/s, the default: mc-consistent-robust-max-decay-stiffness20 has
    // 9985 stable members at it, 9996 at a floor of 0).
    ASSERT_TRUE(committed.contains("stability_floor_per_s")) << name;
    Problem p = LoadProblem(entry.path().string(), {});
    p.plots = false;
    const JobOutput out = RunProblem(p);
    EXPECT_TRUE(out.success) << name;
    EXPECT_EQ(out.summary.value("members", 0), 10000) << name;
    const int values = antenna::testing::ExpectSameValues(committed, out.summary, name, {});
    EXPECT_GE(values, 40) << name;
    ++n;
  }
  EXPECT_EQ(n, 6);
}

}  // namespace
}  // namespace antenna
