#ifndef ANTENNA_DESIGN_FORMULATION_REGISTRY_H_
#define ANTENNA_DESIGN_FORMULATION_REGISTRY_H_

// The objectives and constraint blocks by name: one table each in
// formulation_registry.cc, one line per unit. No name is compared outside
// it; an unknown name is an error naming the registered ones.

#include <memory>
#include <string>
#include <vector>

#include "design/constraint_block.h"
#include "design/objective.h"

namespace antenna {

/// The objective of a name, or null.
const DesignObjective* FindObjective(const std::string& name);
/// The objective of an optimization method's name (design.method); throws
/// std::invalid_argument for a name that is not one (eigop is not an
/// optimization): never a silent default.
const DesignObjective& ObjectiveNamed(const std::string& name);
/// The registered objectives, in registry order.
std::vector<std::string> ObjectiveNames();

/// The block of a name; throws std::invalid_argument for an unknown one.
const ConstraintBlock& ConstraintBlockNamed(const std::string& name);
std::vector<std::string> ConstraintBlockNames();

/// The blocks of a formulation in row order: its objective's, then those the
/// problem adds (FormulationOptions::constraints, design.constraints).
std::vector<std::string> FormulationBlockNames(const FormulationOptions& options);

/// The problem-file keys (in `design:`) that the formulation of `objective`
/// with the added blocks `extra` reads: gain_bound (the search box),
/// constraints, the objective's own keys and those of its blocks, without the
/// bound keys of its epigraph block; each once, in that order.
std::vector<std::string> FormulationKeys(const DesignObjective& objective,
                                         const std::vector<std::string>& extra = {});

/// Whether the formulation of `objective` holds `block` as a constraint to
/// its fixed bound: one of its blocks and not its epigraph (the torque block
/// holds |u| <= u_max except in min_peak_torque, where it is the objective).
bool HoldsAsConstraint(const DesignObjective& objective, const std::string& block);

// The units' factories (each in its own file under objectives/ and
// constraints/), for the registry's tables only.
std::unique_ptr<DesignObjective> MakeMinNormObjective();
std::unique_ptr<DesignObjective> MakeMaxDecayObjective();
std::unique_ptr<DesignObjective> MakeMinPeakTorqueObjective();
std::unique_ptr<DesignObjective> MakeMaxDampingObjective();
std::unique_ptr<DesignObjective> MakeMaxSmoothedDecayObjective();
std::unique_ptr<ConstraintBlock> MakeDecayBlock();
std::unique_ptr<ConstraintBlock> MakeDampingBlock();
std::unique_ptr<ConstraintBlock> MakeWindowsBlock();
std::unique_ptr<ConstraintBlock> MakeTorqueBlock();
std::unique_ptr<ConstraintBlock> MakeBandwidthBlock();
std::unique_ptr<ConstraintBlock> MakeSmoothedDecayBlock();

}  // namespace antenna

#endif  // ANTENNA_DESIGN_FORMULATION_REGISTRY_H_
