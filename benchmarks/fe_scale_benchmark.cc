// The finite-element mast's cost as the mesh grows: assembly of the system
// (free gimbal, final pitch) and its lowest 20 modes by shift-invert Lanczos
// on a CHOLMOD factor, for 10^2 ... 10^5 elements. scripts/fe-scale.sh runs
// each size in its own process, so the peak resident memory counter
// (getrusage) belongs to that size, and writes results/fe/scale.md.
//
// The jobs take at most kMaxFeJobElements (2000): beyond that the lowest
// frequencies lose their digits to rounding (counter omega1_rad_s shows it;
// design/fe-model.md). This measures the cost, which is what grows.

#include <sys/resource.h>

#include <cmath>
#include <numbers>

#include <benchmark/benchmark.h>

#include "fe/fe_analysis.h"
#include "fe/fe_system.h"
#include "fe/sparse_modes.h"

namespace antenna {
namespace {

void BM_FeLowestTwentyModes(benchmark::State& state) {
  const SystemParameters p;
  BeamMesh mesh;
  mesh.elements = static_cast<int>(state.range(0));
  SparseModesOptions options;
  options.modes = 20;
  SparseModes modes;
  int coordinates = 0;
  long nonzeros = 0;
  for (auto _ : state) {
    const FeSystem s = AssembleFeSystem(p, mesh, std::numbers::pi / 2);
    modes = LowestModes(s.stiffness, s.mass, options);
    if (modes.success()) RefineEigenvaluesByEnergy(s, &modes);
    coordinates = s.size();
    nonzeros = s.stiffness.nonZeros() + s.mass.nonZeros();
    benchmark::DoNotOptimize(modes.eigenvalues.data());
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["coordinates"] = coordinates;
  state.counters["nonzeros"] = static_cast<double>(nonzeros);
  state.counters["converged"] = modes.success() ? 1 : 0;
  state.counters["lanczos_operations"] = modes.operations;
  state.counters["factor_s"] = modes.factor_seconds;
  state.counters["solve_s"] = modes.solve_seconds;
  state.counters["omega2_rad_s"] = modes.success() ? std::sqrt(modes.eigenvalues(1)) : 0.0;
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KB on Linux
}
BENCHMARK(BM_FeLowestTwentyModes)
    ->ArgName("elements")
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace antenna

BENCHMARK_MAIN();
