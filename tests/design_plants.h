#ifndef ANTENNA_TESTS_DESIGN_PLANTS_H_
#define ANTENNA_TESTS_DESIGN_PLANTS_H_

// The plant and the state that the loop and structure tests design on.

#include <numbers>

#include "design/closed_loop.h"
#include "linear/linearization.h"
#include "model/antenna_model.h"
#include "report_values.h"

namespace antenna::testing_values {

/// The consistent 4-DOF model linearised at 90 deg, with its m L^3.
inline DesignPlant ConsistentPlantAt90() {
  const AntennaModel model(SystemParameters{}, ModelVariant::kConsistent);
  return {Linearize(model, std::numbers::pi / 2), model.normalization_kgm2()};
}

/// ReportTau2Deviation as the 8 design states.
inline Vector8d Tau2Design() {
  const State x = ReportTau2Deviation();
  return Vector8d(x.data());
}

}  // namespace antenna::testing_values

#endif  // ANTENNA_TESTS_DESIGN_PLANTS_H_
