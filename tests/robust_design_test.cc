// Robust design, second part: the multi-model formulation, the robust design
// job (jobs/robust_design.h), the why of its objectives, the shards, the
// merge and the MPI build.

#include "jobs/robust_design.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "design/formulation.h"
#include "design/formulation_registry.h"
#include "drivers/merge.h"
#include "drivers/run_job.h"
#include "io/output_folder.h"
#include "kinds/problem.h"
#include "io/yaml_reader.h"
#include "jobs/design_job.h"
#include "jobs/montecarlo_job.h"
#include "linear/eigen_analysis.h"
#include "linear/linearization.h"
#include "formulation_check.h"
#include "report_values.h"
#include "summary_values.h"

namespace antenna {
namespace {

// A member's slowest decay by a route of its own: the closed loop
// M q'' + C q' + K q = b u, u = -k_q.q - k_v.q' (k the SI gains), assembled
// here as [[0, I], [-M^-1 (K + b k_q), -M^-1 (C + b k_v)]] from the model's
// linearization and given to Eigen's general eigensolver (the job evaluates
// the first-order pencil through AnalyzeClosedLoop and AnalyzeModes).
double SlowestDecayByHand(const AntennaModel& model, double pitch_angle_rad, const Vector8d& gains_si) {
  const LinearizedSystem lin = Linearize(model, pitch_angle_rad);
  const Eigen::Matrix4d m_inv = lin.mass.inverse();
  Eigen::Matrix<double, 8, 8> a = Eigen::Matrix<double, 8, 8>::Zero();
  a.topRightCorner<4, 4>() = Eigen::Matrix4d::Identity();
  a.bottomLeftCorner<4, 4>() = -m_inv * (lin.stiffness + lin.input * gains_si.head<4>().transpose());
  a.bottomRightCorner<4, 4>() = -m_inv * (lin.damping + lin.input * gains_si.tail<4>().transpose());
  const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>>(a).eigenvalues();
  return (-lambda.real()).minCoeff();
}

// The consistent model with the three stiffnesses scaled, as a design plant
// with the nominal m L^3 (the same physical gains on every member).
DesignPlant Scaled(double f1, double f2, double f4) {
  SystemParameters p;
  p.mast.base_stiffness_Nm_per_rad *= f1;
  p.mast.joint_stiffness_Nm_per_rad *= f2;
  p.antenna.dish_stiffness_Nm_per_rad *= f4;
  const AntennaModel nominal(SystemParameters{}, ModelVariant::kConsistent);
  const AntennaModel model(p, ModelVariant::kConsistent);
  return {Linearize(model, M_PI / 2), nominal.normalization_kgm2()};
}

Vector8d Tau2() { return Vector8d(testing_values::ReportTau2Deviation().data()); }

// A gain vector that stabilizes the consistent model (the consistent EIGOP
// design: the report's gains do not).
Vector8d ConsistentEigop() {
  const DesignPlant plant = Scaled(1, 1, 1);
  const EigopSummary e = DesignEigop(plant, EigopOptions{});
  EXPECT_EQ(e.termination, EigopTermination::kConverged);
  return e.gains;
}

// The multi-model Jacobian against central differences: two weighted members
// and one constraint member (weight 0), each from its own state, every kind.
TEST(RobustFormulation, JacobiansOfAMemberSetEqualCentralDifferences) {
  const Vector8d g = ConsistentEigop();
  std::vector<FormulationMember> members{{Scaled(1, 1, 1), Tau2(), 1.0, 0.0},
                                         {Scaled(0.9, 1.1, 0.95), 0.8 * Tau2(), 0.5, 0.0},
                                         {Scaled(1.1, 0.9, 1.05), 1.2 * Tau2(), 0.0, 0.002}};
  for (const std::string& kind : ObjectiveNames()) {
    FormulationOptions o;
    o.objective = kind;
    o.samples = 41;
    o.horizon_s = 20.0;
    const GainFormulation f(members, o, g);
    ASSERT_EQ(f.num_members(), 3);
    ASSERT_EQ(f.num_constraints(), 3 * f.rows_per_member());
    std::vector<double> x = f.StartingPoint();
    for (double& v : x) v *= 1.01;
    ExpectDerivativesMatchCentralDifferences(f, x, kind);
  }
}

// One member is the single-plant formulation, row for row; a member's rows
// are its own single-plant rows (with its state), so a set is the stack of
// its members; a constraint member has no damping rows (-1) and no slack.
TEST(RobustFormulation, ASetIsTheStackOfItsMembers) {
  const Vector8d g = ConsistentEigop();
  FormulationOptions o;
  o.objective = "max_decay";
  o.samples = 41;
  o.horizon_s = 20.0;
  o.initial_deviation = Tau2();
  const DesignPlant a = Scaled(1, 1, 1), b = Scaled(0.85, 1.15, 0.9);
  const GainFormulation single(a, o, g);
  const GainFormulation set({{a, Tau2(), 1.0, 0.0}, {b, 0.5 * Tau2(), 1.0, 0.0}}, o, g);
  FormulationOptions ob = o;
  ob.initial_deviation = 0.5 * Tau2();
  const GainFormulation only_b(b, ob, g);
  std::vector<double> x = set.StartingPoint();  // s = the worse member's decay
  const int rows = single.num_constraints();
  std::vector<double> c_set(set.num_constraints()), c_a(rows), c_b(rows);
  FormulationWorkspace w1, w2, w3;
  set.Constraints(x.data(), c_set.data(), nullptr, &w1);
  single.Constraints(x.data(), c_a.data(), nullptr, &w2);
  only_b.Constraints(x.data(), c_b.data(), nullptr, &w3);
  for (int i = 0; i < rows; ++i) {
    EXPECT_EQ(c_set[i], c_a[i]) << i;
    EXPECT_EQ(c_set[rows + i], c_b[i]) << i;
  }
  // The start's slack is the worse member's slowest decay: one decay row
  // of that member is active (0), none is positive.
  const double decay_a = AnalyzeClosedLoop(a, g).slowest_decay_rate_per_s;
  const double decay_b = AnalyzeClosedLoop(b, g).slowest_decay_rate_per_s;
  EXPECT_DOUBLE_EQ(x[8], std::min(decay_a, decay_b));
}

// The re-check of a set: the worst member's objective and the largest
// violation; a constraint member only adds its own floor and u_max.
TEST(RobustFormulation, RecheckTakesTheWorstMember) {
  const Vector8d g = ConsistentEigop();
  FormulationOptions o;
  o.objective = "max_decay";
  o.max_torque_Nm = 1e4;
  const DesignPlant a = Scaled(1, 1, 1), b = Scaled(0.85, 1.15, 0.9);
  const double da = AnalyzeClosedLoop(a, g).slowest_decay_rate_per_s;
  const double db = AnalyzeClosedLoop(b, g).slowest_decay_rate_per_s;
  const MembersRecheck r = RecheckMembers({{a, Tau2(), 1.0, 0.0}, {b, Tau2(), 0.5, 0.0}}, g, o);
  EXPECT_DOUBLE_EQ(r.objective, std::min(da, db / 0.5));
  EXPECT_EQ(r.worst_member, da < db / 0.5 ? 0 : 1);
  // b as a constraint member asking more decay than it has: violation
  // = floor - decay, and the objective is a's alone.
  const MembersRecheck c = RecheckMembers({{a, Tau2(), 1.0, 0.0}, {b, Tau2(), 0.0, db + 0.01}}, g, o);
  EXPECT_DOUBLE_EQ(c.objective, da);
  EXPECT_NEAR(c.constraint_violation, 0.01, 1e-12);
}

// Why a worst-case decay over +-20 % stiffness is 0 for every controller:
// on a surface inside the box the second flexible mode (about 7.1 rad/s)
// has a node at the gimbal, where it is uncontrollable from the motor (its
// eigenvalue sensitivity (5.29) vanishes for every gain) and, with no
// structural damping in the model, stays on the imaginary axis. Along the
// line (1 - 0.2 t, 1 + 0.14 t, 1 - 0.2 t) of (lambda1, lambda2, lambda4)
// factors: the sensitivity of Re lambda to a rate gain on the mast's base
// angle (g5) changes sign (it multiplies the mode's gimbal participation),
// and the collocated rate gain on the gimbal angle (g7), whose sensitivity
// is -(participation)^2 times a positive factor, loses its effect there.
TEST(RobustFormulation, SecondModeHasANodeAtTheGimbalInsideTheStiffnessBox) {
  struct Mode2 {
    std::complex<double> lambda;
    double d_re_g5, d_re_g7;
  };
  const auto at = [](double t) {
    const DesignPlant p = Scaled(1 - 0.2 * t, 1 + 0.14 * t, 1 - 0.2 * t);
    const ClosedLoopEigen ce = ClosedLoopEigenSensitivities(p, Vector8d::Zero());
    int k = -1;
    for (int q = 0; q < 8; ++q) {
      if (ce.analysis.eigenvalues(q).imag() > 5.0 && ce.analysis.eigenvalues(q).imag() < 8.5) k = q;
    }
    EXPECT_GE(k, 0);
    return Mode2{ce.analysis.eigenvalues(k), ce.gradients(k, 4).real(), ce.gradients(k, 6).real()};
  };
  const Mode2 nominal = at(0.0), edge = at(1.0);
  EXPECT_NEAR(nominal.lambda.imag(), 6.83, 0.01);  // modes-free: 6.8305 rad/s
  ASSERT_LT(nominal.d_re_g5 * edge.d_re_g5, 0.0) << "no sign change: no node on this line";
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 50; ++i) (at(0.5 * (lo + hi)).d_re_g5 * nominal.d_re_g5 > 0 ? lo : hi) = 0.5 * (lo + hi);
  // Measured: the node at t = 0.934, factors (0.813, 1.131, 0.813).
  EXPECT_GT(lo, 0.9);
  EXPECT_LT(hi, 0.97);
  const Mode2 node = at(0.5 * (lo + hi));
  // The collocated gain keeps its sign (-phi_3^2) and nearly vanishes at the
  // node: below 1e-4 of its nominal effect (measured 20.4 at the nominal).
  for (double t : {0.0, 0.5, 0.9, 1.0}) EXPECT_LT(at(t).d_re_g7, 0.0) << t;
  EXPECT_LT(std::abs(node.d_re_g7), 1e-4 * std::abs(nominal.d_re_g7));
}

// The robust design job, small: the nominal and the 4 corners of +-20 % on
// lambda1 and lambda4, objective nominal, two refinements and a check of 64
// members. Its claims are checked independently: every design member and
// every check member recomputed with the Monte Carlo job's own eigenvalue
// path; the design's nominal decay equals the nominal member's.
TEST(RobustDesign, ClaimsHoldOnAnIndependentRecomputation) {
  const std::string text = R"(kind: design
variant: consistent
design: {method: max_decay, max_torque_Nm: 30, starts: 3, samples: 1201}
verification: {initial_state: own_maneuver}
uncertainty:
  sampling: corners
  parameters:
    mast: {base_stiffness_Nm_per_rad: {factor: [0.8, 1.2]}}
    antenna: {dish_stiffness_Nm_per_rad: {factor: [0.8, 1.2]}}
robust:
  objective: nominal
  member_state: nominal
  refinement: {iterations: 2, search_samples: 16, local_evaluations: 10}
  check: {samples: 64, seed: 3}
)";
  Problem p = ParseProblem(text, "robust.yaml");
  const DesignJobInput& in = std::get<DesignJobInput>(p.input);
  ASSERT_TRUE(in.robust);
  const AntennaModel nominal(p.system, p.variant);
  const DesignJobResult r = RunDesignJob(nominal, in);
  ASSERT_TRUE(r.has_gains) << r.message;
  ASSERT_TRUE(r.robust);
  const RobustDesignResult& rr = *r.robust;
  ASSERT_GE(rr.members.size(), 5u);
  EXPECT_EQ(rr.members[0].origin, "nominal");
  EXPECT_LE(rr.refinement.size(), 2u);
  // The objective is the nominal's decay; every other member is stable.
  // Each member's decay also by the loop assembled by hand: the budget is
  // the eigenvalues' rounding (1e-15 x a condition number ~1e3 of decays
  // ~0.03 1/s), so 1e-9 fails a decay off in its ninth digit.
  const Vector8d si = nominal.normalization_kgm2() * r.gains_report;
  EXPECT_NEAR(r.objective, SlowestDecayByHand(nominal, in.pitch_angle_rad, si), 1e-9);
  for (const RobustMember& m : rr.members) {
    const AntennaModel member(m.parameters, m.variant);
    EXPECT_NEAR(SlowestDecayByHand(member, in.pitch_angle_rad, si), m.at_design.closed_loop.slowest_decay_rate_per_s,
                1e-9)
        << m.origin;
    const MemberOutcome mc = EvaluateMember(member, in.pitch_angle_rad, si);
    ASSERT_TRUE(mc.evaluated);
    EXPECT_NEAR(mc.slowest_decay_rate_per_s, m.at_design.closed_loop.slowest_decay_rate_per_s, 1e-9) << m.origin;
    if (r.success) EXPECT_TRUE(mc.stable) << m.origin;
  }
  ASSERT_TRUE(rr.check);
  const DenseCheck& c = *rr.check;
  ASSERT_EQ(c.samples, 64);
  UncertaintySpec spec = *in.robust->uncertainty;
  spec.sampling = SamplingKind::kLatinHypercube;
  spec.samples = 64;
  spec.seed = 3;
  const MemberSampler sampler(spec, p.system);
  std::int64_t stable = 0;
  for (std::int64_t k = 0; k < 64; ++k) {
    const AntennaModel member(sampler.Member(k), p.variant);
    const MemberOutcome mc = EvaluateMember(member, in.pitch_angle_rad, si);
    EXPECT_NEAR(mc.slowest_decay_rate_per_s, c.members[k].slowest_decay_rate_per_s, 1e-9) << k;
    EXPECT_NEAR(SlowestDecayByHand(member, in.pitch_angle_rad, si), c.members[k].slowest_decay_rate_per_s, 1e-9) << k;
    stable += mc.stable;
  }
  EXPECT_EQ(stable, c.stable);
  // The same design with one thread (the members and the search are the
  // same whatever the thread count).
  DesignJobInput one = in;
  one.threads = 1;
  const DesignJobResult r1 = RunDesignJob(nominal, one);
  EXPECT_EQ(r1.gains_report, r.gains_report);
  EXPECT_EQ(r1.robust->check->stable, c.stable);
}

// The committed robust design problems, the stiffness box with a smaller
// search and check (the committed settings take 49 minutes: design/robust.md):
// the design set of the nominal and 8 corners and the 4 members of one
// refinement, a check of 8 samples that finds 1 unstable (so the design
// ends verification_failed); the cross-variant design with 4 of its 16
// starts (the best is start 0) gives the values of its committed result.
// No start is cut by the solver's time cap (design.max_time_s, 60 s by
// default: a loaded sanitizer build reached it and chose another design).
TEST(RobustDesign, CommittedProblemsRun) {
  const std::vector<std::string> smaller = {"robust.refinement.iterations=1", "robust.refinement.search_samples=8",
                                            "robust.refinement.local_evaluations=4", "robust.check.samples=8",
                                            "design.starts=2", "design.max_time_s=1e5"};
  const Problem a = LoadProblem(std::string(ANTENNA_SOURCE_DIR) + "/problems/consistent/robust-max-decay-stiffness20.yaml",
                                smaller);
  const JobOutput ra = RunProblem(a);
  EXPECT_FALSE(ra.success);
  EXPECT_EQ(ra.summary["termination"], "verification_failed");
  EXPECT_NE(ra.failure.find("after 1 refinements; the dense check finds 1 of 8 members unstable or not evaluated and 0 "
                            "above max_torque_Nm"),
            std::string::npos)
      << ra.failure;
  ASSERT_TRUE(ra.summary.contains("robust"));
  ASSERT_EQ(ra.summary["robust"]["members"].size(), 13u);
  for (const auto& m : ra.summary["robust"]["members"]) {
    EXPECT_TRUE(m["at_design"]["evaluated"].get<bool>());
    EXPECT_LE(m["at_design"]["peak_torque_Nm"].get<double>(), 30.0 * (1 + 1e-6));
  }
  const nlohmann::json& check = ra.summary["robust"]["check"];
  EXPECT_EQ(check["samples"], 8);
  EXPECT_EQ(check["evaluated"], 8);
  EXPECT_EQ(check["stable"], 7);
  EXPECT_EQ(check["within_torque"], 8);
  const Problem b = LoadProblem(std::string(ANTENNA_SOURCE_DIR) + "/problems/robust/both-variants.yaml", {"design.starts=4", "design.max_time_s=1e5"});
  const JobOutput rb = RunProblem(b);
  EXPECT_TRUE(rb.success) << rb.failure;
  ASSERT_EQ(rb.summary["robust"]["members"].size(), 2u);
  for (const auto& m : rb.summary["robust"]["members"]) {
    EXPECT_TRUE(m["at_design"]["stable"].get<bool>());
    EXPECT_LE(m["at_design"]["peak_torque_Nm"].get<double>(), 30.0 * (1 + 1e-6));
  }
  const int values = antenna::testing::ExpectSameValues(
      antenna::testing::CommittedSummary(std::string(ANTENNA_SOURCE_DIR) + "/results/robust/both-variants/summary.json"),
      rb.summary, "both-variants",
      {"evaluations", "iterations", "steps", "rhs_evaluations", "starts", "best_reached_by_starts", "overrides",
       "max_time_s"});  // the run's own settings: its starts and its time cap
  EXPECT_GE(values, 150);
}

// Bad input of a robust design: one line at its key, exit 2.
std::string ErrorOf(const std::string& text) {
  try {
    RunProblem(ParseProblem(text, "r.yaml"));
  } catch (const ProblemError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RobustDesign, BadInputIsOneLineAtItsKey) {
  const std::string head = "kind: design\nvariant: consistent\ndesign: {method: max_decay}\n";
  EXPECT_EQ(ErrorOf(head + "models: []\n"), "r.yaml:4: models: the model set is empty: give at least one model or "
                                            "leave the key out");
  EXPECT_EQ(ErrorOf(head + "models:\n  - {name: a, weight: -1}\n"), "r.yaml:5: models[0].weight: must be in (0, 1000] (found -1)");
  EXPECT_EQ(ErrorOf(head + "robust: {include_nominal: false}\n"),
            "r.yaml:4: robust.include_nominal: the model set is empty (no models, no uncertainty, include_nominal false)");
  EXPECT_NE(ErrorOf(head + "robust: {refinement: {iterations: 3}}\n").find("needs an uncertainty: box"),
            std::string::npos);
  EXPECT_NE(ErrorOf("kind: design\nvariant: consistent\ndesign: {method: eigop}\nmodels:\n  - {name: a}\n")
                .find("needs an optimization method"),
            std::string::npos);
  EXPECT_NE(ErrorOf(head + "robust: {objective: best}\n").find("robust.objective"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "models:\n  - {name: a, model: {mast: {no_such: 1}}}\n").find("unknown key"),
            std::string::npos);
  // member_state own_maneuver needs the own maneuver of the nominal.
  EXPECT_NE(ErrorOf(head + "models:\n  - {name: a}\n").find("robust.member_state"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "uncertainty:\n  sampling: corners\n  parameters:\n    mast: "
                           "{base_stiffness_Nm_per_rad: {factor: [1.2, 0.8]}}\n")
                .find("the lower bound must be below the upper bound"),
            std::string::npos);
  EXPECT_NE(ErrorOf(head + "robust: {member_state: nominal, check: {samples: -1}}\n").find("robust.check.samples"),
            std::string::npos);
}

// Shards: every member in exactly one slice; --shard parsing.
TEST(Shards, SlicesCoverEveryMemberOnce) {
  for (std::int64_t n : {0, 1, 7, 10000}) {
    for (int count : {1, 2, 3, 16}) {
      std::int64_t next = 0;
      for (int k = 0; k < count; ++k) {
        std::int64_t a, b;
        ShardSlice(n, k, count, &a, &b);
        EXPECT_EQ(a, next);
        EXPECT_LE(b - a, n / count + 1);
        next = b;
      }
      EXPECT_EQ(next, n);
    }
  }
  int k = 0, n = 0;
  std::string error;
  EXPECT_TRUE(ParseShard("2/5", nullptr, &k, &n, &error));
  EXPECT_EQ(k, 2);
  EXPECT_EQ(n, 5);
  EXPECT_TRUE(ParseShard("5", "4", &k, &n, &error));
  EXPECT_EQ(k, 4);
  EXPECT_FALSE(ParseShard("5/5", nullptr, &k, &n, &error));
  EXPECT_EQ(error, "shard K = 5 must be below N = 5 (K counts from 0)");
  EXPECT_FALSE(ParseShard("5", nullptr, &k, &n, &error));
  EXPECT_FALSE(ParseShard("1/0", nullptr, &k, &n, &error));
  EXPECT_FALSE(ParseShard("-1/3", nullptr, &k, &n, &error));
  EXPECT_FALSE(ParseShard("a/b", nullptr, &k, &n, &error));
}

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

int Cli(const std::string& args) { return std::system((std::string(ANTENNA_CLI) + " " + args + " >/dev/null 2>&1").c_str()) >> 8; }

// Three shards merged equal the single run: the same members.csv, byte for
// byte, and the same summary but for execution, shard and wall times; the
// merge refuses shards of another job, a missing and a repeated shard.
TEST(Shards, MergedShardsEqualTheSingleRun) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("antenna-shards-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string problem = std::string(ANTENNA_SOURCE_DIR) + "/problems/robust/mc-consistent-eigop-stiffness20.yaml";
  const std::string d = dir.string();
  ASSERT_EQ(Cli("run " + problem + " --no-plots --quiet --out " + d + "/whole"), 0);
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(Cli("run " + problem + " --no-plots --quiet --shard " + std::to_string(k) + "/3 --out " + d + "/s" +
                  std::to_string(k)),
              0);
  }
  ASSERT_EQ(Cli("merge " + d + "/s2 " + d + "/s0 " + d + "/s1 --no-plots --out " + d + "/merged"), 0);
  EXPECT_EQ(Slurp(dir / "whole/members.csv"), Slurp(dir / "merged/members.csv"));
  EXPECT_EQ(Slurp(dir / "whole/histogram.csv"), Slurp(dir / "merged/histogram.csv"));
  auto whole = nlohmann::json::parse(Slurp(dir / "whole/summary.json"));
  auto merged = nlohmann::json::parse(Slurp(dir / "merged/summary.json"));
  EXPECT_EQ(merged["execution"]["merged_shards"], 3);
  for (auto* j : {&whole, &merged})
    for (const char* k : {"execution", "wall_time_s", "job_wall_time_s"}) j->erase(k);
  EXPECT_EQ(whole, merged);
  // With the nonlinear check of every member (4 members, 30 s): the same.
  const std::string sim = " --set 'montecarlo.simulation={horizon_s: 30, output_points: 301}' --set uncertainty.samples=4";
  ASSERT_EQ(Cli("run " + problem + sim + " --no-plots --quiet --out " + d + "/sim"), 0);
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(Cli("run " + problem + sim + " --no-plots --quiet --shard " + std::to_string(k) + "/2 --out " + d +
                  "/sim" + std::to_string(k)),
              0);
  }
  ASSERT_EQ(Cli("merge " + d + "/sim0 " + d + "/sim1 --no-plots --out " + d + "/simmerged"), 0);
  EXPECT_EQ(Slurp(dir / "sim/members.csv"), Slurp(dir / "simmerged/members.csv"));
  const auto sim_summary = nlohmann::json::parse(Slurp(dir / "sim/summary.json"));
  EXPECT_EQ(sim_summary["simulation"]["simulated"], 4);
  EXPECT_LE(sim_summary["simulation"]["peak_torque_Nm"]["max"].get<double>(), 30.0);  // clipped at saturation_Nm
  // Bad merges: exit 2, nothing written.
  EXPECT_EQ(Cli("merge " + d + "/s0 " + d + "/s1 --out " + d + "/m2"), 2);               // shard 2 missing
  EXPECT_EQ(Cli("merge " + d + "/s0 " + d + "/s0 " + d + "/s1 --out " + d + "/m2"), 2);  // shard 0 twice
  EXPECT_EQ(Cli("merge " + d + "/whole --out " + d + "/m2"), 2);                         // not a shard
  ASSERT_EQ(Cli("run " + problem + " --no-plots --quiet --shard 1/3 --set uncertainty.seed=9 --out " + d + "/other"), 0);
  EXPECT_EQ(Cli("merge " + d + "/s0 " + d + "/other " + d + "/s2 --out " + d + "/m2"), 2);  // another job
  EXPECT_FALSE(fs::exists(dir / "m2"));
  // --shard K >= N, and a sharded job of another kind: exit 2.
  EXPECT_EQ(Cli("run " + problem + " --shard 3/3 --out " + d + "/bad"), 2);
  EXPECT_EQ(Cli("run " + std::string(ANTENNA_SOURCE_DIR) + "/problems/consistent/modes-free.yaml --shard 0/2 --out " +
                d + "/bad"),
            2);
  EXPECT_FALSE(fs::exists(dir / "bad"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace antenna
