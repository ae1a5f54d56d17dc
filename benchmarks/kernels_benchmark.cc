// Google Benchmark microbenchmarks of the toolkit's kernels. Build with
// -DANTENNA_BUILD_BENCHMARKS=ON; scripts/bench.sh runs them with JSON output
// into results/kernels_benchmark.json.

#include <benchmark/benchmark.h>

#include <cmath>

#include <Eigen/LU>

#include "fe/fe_maneuver.h"
#include "sim/torque_profile.h"

#include "design/closed_loop.h"
#include "design/controller.h"
#include "fe/fe_analysis.h"
#include "robust/loop_margins.h"
#include "design/eigop.h"
#include "design/formulation.h"
#include "design/smoothed_abscissa.h"
#include "design/solve_gain_problem.h"
#include "design/torque_peaks.h"
#include "dynamics/lagrange.h"
#include "dynamics/mass_matrix_series.h"
#include "linear/eigen_analysis.h"
#include "sim/simulation.h"

namespace antenna {
namespace {

ModelVariant Variant(const benchmark::State& state) {
  return state.range(0) == 0 ? ModelVariant::kReport1992 : ModelVariant::kConsistent;
}

void BM_MassMatrix(benchmark::State& state) {
  const AntennaModel model(SystemParameters{}, Variant(state));
  Eigen::Vector4d q(1e-4, -2e-4, 0.7, 3e-4);
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.MassMatrix(q));
    q(2) += 1e-9;
  }
}
BENCHMARK(BM_MassMatrix)->Arg(0)->Arg(1)->ArgName("consistent");

void BM_RightHandSide(benchmark::State& state) {
  const AntennaModel model(SystemParameters{}, Variant(state));
  Eigen::Vector4d q(1e-4, -2e-4, 0.7, 3e-4), qd(1e-5, -3e-5, 2e-2, 2e-3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(Accelerations(model, q, qd, 30.0, 0.0));
    q(2) += 1e-9;
  }
}
BENCHMARK(BM_RightHandSide)->Arg(0)->Arg(1)->ArgName("consistent");

// The simulator's right-hand side: M and h from the trigonometric series,
// the closed-form 4x4 solve (dynamics/mass_matrix_series.h).
void BM_SeriesRightHandSide(benchmark::State& state) {
  const AntennaModel model(SystemParameters{}, Variant(state));
  const MassMatrixSeries series(model);
  Eigen::Vector4d q(1e-4, -2e-4, 0.7, 3e-4), qd(1e-5, -3e-5, 2e-2, 2e-3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(SeriesAccelerations(model, series, q, qd, 30.0, 0.0));
    q(2) += 1e-9;
  }
}
BENCHMARK(BM_SeriesRightHandSide)->Arg(0)->Arg(1)->ArgName("consistent");

DesignPlant Plant(ModelVariant v) {
  const AntennaModel model(SystemParameters{}, v);
  return {Linearize(model, 1.5707963267948966), model.normalization_kgm2()};
}

Vector8d ReportGains() {
  return (Vector8d() << -9.0716e-3, 3.6000e-3, 2.0000e-3, -2.3008e-4, -6.4060e-2, 1.9892e-2,
          2.7535e-3, 1.5554e-3).finished();
}

void BM_EigenproblemWithLeftAndRightVectors(benchmark::State& state) {
  const DesignPlant plant = Plant(ModelVariant::kReport1992);
  const Eigen::MatrixXd a = plant.A(), b = plant.ClosedLoopB(ReportGains());
  for (auto _ : state) benchmark::DoNotOptimize(AnalyzeModes(a, b));
}
BENCHMARK(BM_EigenproblemWithLeftAndRightVectors);

void BM_SensitivityMatrix(benchmark::State& state) {
  const DesignPlant plant = Plant(ModelVariant::kReport1992);
  for (auto _ : state) benchmark::DoNotOptimize(ClosedLoopEigenSensitivities(plant, ReportGains()));
}
BENCHMARK(BM_SensitivityMatrix);

void BM_ManeuverSimulation(benchmark::State& state) {
  const AntennaModel model(SystemParameters{}, Variant(state));
  MotorLaw motor;
  motor.profile = BangBangProfile(30.0, model.RigidAntennaInertia(), 1.5707963267948966);
  SimulationSetup setup;
  setup.t_end_s = motor.profile.end_time_s() + 70.0;
  setup.output_points = 301;
  setup.integrator.relative_tolerance = 1e-10;  // the speed target
  setup.integrator.absolute_tolerance = 1e-12;
  setup.integrator.method = static_cast<IntegratorMethod>(state.range(1));
  long rhs = 0;
  for (auto _ : state) {
    const SimulationResult r = SimulateNonlinear(model, motor, setup);
    rhs = r.integration.stats.rhs_evaluations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["rhs_evaluations"] = static_cast<double>(rhs);
}
BENCHMARK(BM_ManeuverSimulation)
    ->ArgsProduct({{0, 1}, {static_cast<int>(IntegratorMethod::kBulirschStoerDense),
                            static_cast<int>(IntegratorMethod::kDop853),
                            static_cast<int>(IntegratorMethod::kCvodeAdams)}})
    ->ArgNames({"consistent", "method"})
    ->Unit(benchmark::kMillisecond);

void BM_EigopDesign(benchmark::State& state) {
  const DesignPlant plant = Plant(ModelVariant::kReport1992);
  int iterations = 0;
  for (auto _ : state) {
    const EigopSummary s = DesignEigop(plant);
    iterations = s.iterations;
    benchmark::DoNotOptimize(s);
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_EigopDesign)->Unit(benchmark::kMicrosecond);


// The tau2 state of the report's table in 3.5 (th3 - pi/2).
Vector8d Tau2() {
  return (Vector8d() << 2.053e-4, 4.311e-4, -1.7963e-3, 9.252e-4, -6.438e-6, -1.157e-4, -6.173e-3, 9.496e-3)
      .finished();
}

void BM_TorquePeaksWithGradient(benchmark::State& state) {
  const DesignPlant plant = Plant(ModelVariant::kReport1992);
  TorquePeakOptions o;
  o.max_peaks = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(ClosedLoopTorquePeaks(plant, ReportGains(), Tau2(), 120.0, o));
}
BENCHMARK(BM_TorquePeaksWithGradient)->Arg(1)->Arg(10)->Arg(20)->Arg(40)->ArgName("max_peaks")->Unit(benchmark::kMicrosecond);

FormulationOptions Formulation(int kind) {
  FormulationOptions f;
  f.objective = kind == 0 ? "min_norm" : kind == 1 ? "max_decay" : "min_peak_torque";
  f.initial_deviation = Tau2();
  return f;
}

// One closed-loop evaluation with the Jacobian (what a gradient solver asks
// for per iteration), default options (local reduction, 40 peaks).
void BM_FormulationConstraintsWithJacobian(benchmark::State& state) {
  const DesignPlant plant = Plant(ModelVariant::kReport1992);
  const GainFormulation f(plant, Formulation(static_cast<int>(state.range(0))), ReportGains());
  std::vector<double> x = f.StartingPoint();
  std::vector<double> c(f.num_constraints()), jac(static_cast<size_t>(f.num_constraints()) * f.num_variables());
  for (auto _ : state) {
    FormulationWorkspace w;  // a fresh workspace: no cached evaluation
    f.Constraints(x.data(), c.data(), jac.data(), &w);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_FormulationConstraintsWithJacobian)->Arg(0)->Arg(1)->Arg(2)->ArgName("kind")->Unit(benchmark::kMicrosecond);

// One start of a gradient solver on the report-1992 plant from the EIGOP
// design (the target: <= 20 ms median). kind 0 min_norm, 1
// max_decay, 2 min_peak_torque; LD_SLSQP.
void BM_GradientSolverStart(benchmark::State& state) {
  const DesignPlant plant = Plant(ModelVariant::kReport1992);
  const EigopSummary eigop = DesignEigop(plant);
  SolverOptions s;
  s.algorithm = "LD_SLSQP";
  int evaluations = 0;
  for (auto _ : state) {
    const GainFormulation f(plant, Formulation(static_cast<int>(state.range(0))), eigop.gains);
    const OptimizationResult r = SolveGainProblem(f, s);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["evaluations"] = evaluations;
}
BENCHMARK(BM_GradientSolverStart)->Arg(0)->Arg(1)->Arg(2)->ArgName("kind")->Unit(benchmark::kMillisecond);

// The slew on the FE mast (fe/fe_maneuver.h) as the fe_modes job runs it:
// 200 elements, 8 beam modes, the 30 Nm bang-bang to 90 deg, on the shared
// integrator (DOP853, rtol 1e-10, atol 1e-12). The target: <= 0.3 s.
void BM_FeSlew(benchmark::State& state) {
  const SystemParameters p;
  BeamMesh mesh;
  mesh.elements = 200;
  const AntennaModel model(p, ModelVariant::kConsistent);
  const TorqueProfile profile = BangBangProfile(30.0, model.RigidAntennaInertia(), std::numbers::pi / 2);
  FeManeuverOptions options;
  options.beam_modes = static_cast<int>(state.range(0));
  FeManeuverResult r;
  for (auto _ : state) {
    r = SimulateFeManeuver(p, mesh, profile, std::numbers::pi / 2, options);
    benchmark::DoNotOptimize(r.q.data());
  }
  state.counters["rhs_evaluations"] = static_cast<double>(r.stats.rhs_evaluations);
  state.counters["steps"] = static_cast<double>(r.stats.steps);
  state.counters["completed"] = r.completed() ? 1 : 0;
}
BENCHMARK(BM_FeSlew)->Arg(8)->ArgName("beam_modes")->Unit(benchmark::kMillisecond);

// A modal model of r modes at 0.5, 1, 1.5, ... rad/s with 0.5 % damping and
// made-up input and sensor rows: the sizes of fe_modes' reduction.
FeModalModel SyntheticModalModel(int r) {
  FeModalModel m;
  m.omega2.resize(r);
  m.input.resize(r);
  m.sensors.resize(4, r);
  for (int i = 0; i < r; ++i) {
    m.omega2(i) = std::pow(0.5 * (i + 1), 2);
    m.input(i) = 0.1 * std::cos(1.3 * i);
    for (int j = 0; j < 4; ++j) m.sensors(j, i) = 0.3 * std::sin(0.7 * i + j);
  }
  m.damping = (2.0 * 0.005 * m.omega2.array().sqrt()).matrix().asDiagonal();
  return m;
}

// One closed-loop evaluation with the Jacobian on a plant of any size
// (design/formulation.h with a SystemMember): max_decay of the collocated
// gains (th3 - alpha and the gimbal rate) on the modal model of r modes
// (as BM_LoopMarginsModal's, 0.5 % damping), optionally through a 20 rad/s
// roll-off (arg 1), from a made-up modal state; default options (local
// reduction, 2401 samples, 40 peaks). Against the 4-DOF plant's
// BM_FormulationConstraintsWithJacobian: what the loop of 2r (+2) states costs.
void BM_SystemConstraintsWithJacobian(benchmark::State& state) {
  const int r = static_cast<int>(state.range(0));
  const FeModalModel m = SyntheticModalModel(r);
  SystemMember member{FeModalSystem(m), Eigen::VectorXd::Zero(2 * r)};
  for (int i = 0; i < r; ++i) member.initial_state(i) = 1e-3 / (1.0 + i);
  FormulationOptions f;
  f.objective = "max_decay";
  f.controller.structure = "measured_states";
  f.controller.measured_states = {"th3_minus_alpha_rad", "th3_rate_rad_s"};
  f.controller.measurement_filter_rad_s = state.range(1) ? 20.0 : 0.0;
  Vector8d g = Vector8d::Zero();
  g(2) = 1.0;
  g(6) = 1.0;
  const GainFormulation form({member}, 1.0, f, g);
  std::vector<double> x = form.StartingPoint();
  std::vector<double> c(form.num_constraints()), jac(static_cast<size_t>(form.num_constraints()) * form.num_variables());
  for (auto _ : state) {
    FormulationWorkspace w;
    form.Constraints(x.data(), c.data(), jac.data(), &w);
    benchmark::DoNotOptimize(c);
  }
  state.counters["states"] = form.loop(0).loop.num_states();
}
BENCHMARK(BM_SystemConstraintsWithJacobian)
    ->Args({4, 0})
    ->Args({12, 0})
    ->Args({12, 1})
    ->Args({30, 0})
    ->ArgNames({"modes", "rolloff"})
    ->Unit(benchmark::kMicrosecond);

// The loop margins at the motor (robust/loop_margins.h) on a modal model
// of r modes (2r states; 0.5 % damping, the sizes of fe_modes' reduction:
// r = 60 by default) with a state feedback through the 8 sensor outputs;
// the default grid (6 decades, 400 per decade) and its refinements, each
// frequency one Hessenberg solve (TB05AD).
void BM_LoopMarginsModal(benchmark::State& state) {
  const int r = static_cast<int>(state.range(0));
  const FeModalModel m = SyntheticModalModel(r);
  Vector8d k;
  k << 0.2, 0.1, 0.3, 0.0, 0.4, 0.1, 0.5, 0.0;
  const StateSpaceSystem plant = FeModalSystem(m), controller = StateFeedbackController(k);
  LoopMargins margins;
  for (auto _ : state) {
    margins = ComputeLoopMargins(plant, controller);
    benchmark::DoNotOptimize(margins.stability_margin);
  }
  state.counters["states"] = 2.0 * r;
  state.counters["stable"] = margins.closed_loop_stable ? 1 : 0;
}
BENCHMARK(BM_LoopMarginsModal)->Arg(4)->Arg(20)->Arg(60)->ArgName("modes")->Unit(benchmark::kMillisecond);

// The smoothed spectral abscissa with its gradient (design/smoothed_abscissa.h:
// one DGEES, then two SB03MY solves per Newton step) on a stable random
// n x n matrix, and, for comparison, what one Newton step cost in the
// Kronecker form it replaced (an n^2 x n^2 LU, solved for P and Q).
Eigen::MatrixXd StableRandom(int n) {
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = std::sin(1.7 * i + 0.9 * j + 0.3);
  return a - 3.0 * std::sqrt(static_cast<double>(n)) * Eigen::MatrixXd::Identity(n, n);
}
void BM_SmoothedAbscissa(benchmark::State& state) {
  const Eigen::MatrixXd a = StableRandom(static_cast<int>(state.range(0)));
  SmoothedAbscissa r;
  for (auto _ : state) {
    r = SmoothedSpectralAbscissa(a, 1e-5, true);
    benchmark::DoNotOptimize(r.value);
  }
  state.counters["newton_steps"] = r.iterations;
  state.counters["ok"] = r.ok ? 1 : 0;
}
BENCHMARK(BM_SmoothedAbscissa)->Arg(8)->Arg(16)->Arg(32)->ArgName("n")->Unit(benchmark::kMicrosecond);
void BM_KroneckerLyapunovStep(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  const Eigen::MatrixXd m = StableRandom(static_cast<int>(n));
  const Eigen::VectorXd rhs = -Eigen::VectorXd::Map(Eigen::MatrixXd::Identity(n, n).eval().data(), n * n);
  for (auto _ : state) {
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n * n, n * n);
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index l = 0; l < n; ++l) {
          k(j * n + i, j * n + l) += m(l, i);
          k(j * n + i, l * n + i) += m(l, j);
        }
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(k);
    Eigen::VectorXd p = lu.solve(rhs), q = lu.transpose().solve(rhs);
    benchmark::DoNotOptimize(p.data());
    benchmark::DoNotOptimize(q.data());
  }
}
BENCHMARK(BM_KroneckerLyapunovStep)->Arg(8)->Arg(16)->ArgName("n")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace antenna

BENCHMARK_MAIN();
