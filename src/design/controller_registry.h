#ifndef ANTENNA_DESIGN_CONTROLLER_REGISTRY_H_
#define ANTENNA_DESIGN_CONTROLLER_REGISTRY_H_

// The controller structures by name: one table in controller_registry.cc,
// one line per structure (its name, its problem-file keys in `design:`, its
// factory in its own file under design/controllers/). No structure name is
// compared outside it. Adding a structure: design/architecture.md.

#include <string>
#include <vector>

#include "design/controller.h"
#include "design/controller_options.h"

namespace antenna {

/// The registered structures, in registry order.
std::vector<std::string> ControllerStructureNames();
/// The problem-file keys (in `design:`) of the structure `name` (empty for
/// an unknown one).
std::vector<std::string> ControllerStructureKeys(const std::string& name);
/// The keys of every structure, each once.
std::vector<std::string> AllControllerStructureKeys();
/// The structure of `options` for a plant of normalization m L^3; throws
/// std::invalid_argument for an unknown structure or options it refuses.
GainStructure MakeControllerStructure(const ControllerOptions& options, double normalization_kgm2);

// The structures' factories (each in its own file under controllers/), for
// the registry's table only.
GainStructure MakeStateFeedbackStructure(const ControllerOptions& options, double normalization_kgm2);
GainStructure MakeMeasuredStatesStructure(const ControllerOptions& options, double normalization_kgm2);

}  // namespace antenna

#endif  // ANTENNA_DESIGN_CONTROLLER_REGISTRY_H_
