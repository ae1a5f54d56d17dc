// state_feedback: u = -m L^3 g^T z with all 8 states measured (5.37), the
// report's controller; p = g.

#include <stdexcept>

#include "design/controller_registry.h"

namespace antenna {

GainStructure MakeStateFeedbackStructure(const ControllerOptions& options, double normalization_kgm2) {
  if (!options.measured_states.empty()) {
    throw std::invalid_argument("measured_states: only with controller: measured_states (state_feedback measures all 8)");
  }
  return StateFeedbackStructure(normalization_kgm2, options.measurement_filter_rad_s);
}

}  // namespace antenna
