#ifndef ANTENNA_DESIGN_MULTI_START_H_
#define ANTENNA_DESIGN_MULTI_START_H_

// The starts of a multi-start gain design: the given start, the EIGOP
// family (the same homotopy with other damping targets), then seeded random
// perturbations of the given start. Deterministic: the same arguments give
// the same starts on every machine and for every thread count.

#include <cstdint>
#include <string>
#include <vector>

#include "design/closed_loop.h"
#include "design/eigop.h"

namespace antenna {

/// The EIGOP family's damping targets (all four modes), in the order they
/// are tried after the given start.
inline constexpr double kEigopFamilyDampingRatios[] = {0.15, 0.2, 0.05, 0.25, 0.3};

struct StartPoint {
  Vector8d gains = Vector8d::Zero();  ///< report units
  std::string origin;                 ///< "given", "eigop beta=0.15", "random 3"
};

/// `count` starts (1..256): start 0 is `first`; then the EIGOP designs with
/// `eigop` but damping targets kEigopFamilyDampingRatios (those that
/// converge and differ from `first`); then random starts, each gain of
/// `first` times a factor in [0.75, 1.25] drawn from a generator seeded by
/// (seed, k). Throws std::invalid_argument for count out of range.
std::vector<StartPoint> MultiStartPoints(const DesignPlant& plant, const Vector8d& first, const EigopOptions& eigop,
                                         int count, std::uint64_t seed);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_MULTI_START_H_
