// Google Benchmark microbenchmarks of the toolkit's kernels. Build with
// -DANTENNA_BUILD_BENCHMARKS=ON; scripts/bench.sh runs them with JSON output
// into results/kernels_benchmark.json.

#include <benchmark/benchmark.h>

#include "design/closed_loop.h"
#include "design/eigop.h"
#include "dynamics/lagrange.h"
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
  long rhs = 0;
  for (auto _ : state) {
    const SimulationResult r = SimulateNonlinear(model, motor, setup);
    rhs = r.integration.stats.rhs_evaluations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["rhs_evaluations"] = static_cast<double>(rhs);
}
BENCHMARK(BM_ManeuverSimulation)->Arg(0)->Arg(1)->ArgName("consistent")->Unit(benchmark::kMillisecond);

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

}  // namespace
}  // namespace antenna

BENCHMARK_MAIN();
