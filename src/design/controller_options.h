#ifndef ANTENNA_DESIGN_CONTROLLER_OPTIONS_H_
#define ANTENNA_DESIGN_CONTROLLER_OPTIONS_H_

// Which controller structure a design optimises (design.controller) and the
// options of the structures (design/controller_registry.h).

#include <string>
#include <vector>

namespace antenna {

struct ControllerOptions {
  /// The structure by its registry name: state_feedback (all 8 states
  /// measured, the report's (5.37)) or measured_states.
  std::string structure = "state_feedback";
  /// measured_states: the measured states by name (DesignStateNames():
  /// th1_rad ... th4_rate_rad_s), each once, 1 to 8 of them; the gains on
  /// the others are 0.
  std::vector<std::string> measured_states;
  /// A first-order roll-off of every measured signal at this corner
  /// [rad/s] (GainStructure), 0 for none: a controller with states
  /// (design.measurement_filter_rad_s, 0 or in (0, 1e4]). Its states start
  /// at 0 when the loop closes: in the design's loop, the re-check and the
  /// maneuver verification alike.
  double measurement_filter_rad_s = 0.0;
  /// The structure is registered and its options build it (the messages
  /// are the structure's own).
  bool IsValid(std::string* error) const;
};

}  // namespace antenna

#endif  // ANTENNA_DESIGN_CONTROLLER_OPTIONS_H_
