#include "design/multi_start.h"

#include <cstdio>
#include <random>
#include <stdexcept>

namespace antenna {

std::vector<StartPoint> MultiStartPoints(const DesignPlant& plant, const Vector8d& first, const EigopOptions& eigop,
                                         int count, std::uint64_t seed) {
  if (count < 1 || count > 256) throw std::invalid_argument("starts: must be between 1 and 256");
  std::vector<StartPoint> starts{{first, "given"}};
  for (double beta : kEigopFamilyDampingRatios) {
    if (static_cast<int>(starts.size()) >= count) break;
    EigopOptions o = eigop;
    o.damping_ratios.assign(o.modes.size(), beta);
    const EigopSummary s = DesignEigop(plant, o);
    if (s.termination != EigopTermination::kConverged || !s.gains.allFinite()) continue;
    if ((s.gains - first).norm() <= 1e-9 * first.norm()) continue;
    char origin[48];
    std::snprintf(origin, sizeof origin, "eigop beta=%.2f", beta);
    starts.push_back({s.gains, origin});
  }
  for (int k = static_cast<int>(starts.size()); k < count; ++k) {
    // The generator's raw output, not a distribution object: the standard
    // fixes mt19937_64's sequence, not that of uniform_real_distribution.
    std::mt19937_64 rng(seed * 1000003ULL + static_cast<std::uint64_t>(k));
    Vector8d g = first;
    for (int i = 0; i < 8; ++i) g(i) *= 0.75 + 0.5 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
    starts.push_back({g, "random " + std::to_string(k)});
  }
  return starts;
}

}  // namespace antenna
