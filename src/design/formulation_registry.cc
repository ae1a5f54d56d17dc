#include "design/formulation_registry.h"

#include <algorithm>
#include <stdexcept>

namespace antenna {
namespace {

// One line per unit: its factory. The name is the unit's own name().
std::vector<std::unique_ptr<DesignObjective>> MakeObjectives() {
  std::vector<std::unique_ptr<DesignObjective>> units;
  units.push_back(MakeMinNormObjective());
  units.push_back(MakeMaxDecayObjective());
  units.push_back(MakeMinPeakTorqueObjective());
  units.push_back(MakeMaxDampingObjective());
  units.push_back(MakeMaxSmoothedDecayObjective());
  return units;
}

std::vector<std::unique_ptr<ConstraintBlock>> MakeBlocks() {
  std::vector<std::unique_ptr<ConstraintBlock>> units;
  units.push_back(MakeDecayBlock());
  units.push_back(MakeDampingBlock());
  units.push_back(MakeWindowsBlock());
  units.push_back(MakeTorqueBlock());
  units.push_back(MakeBandwidthBlock());
  units.push_back(MakeSmoothedDecayBlock());
  return units;
}

// The tables, built once (immutable afterwards; thread-safe initialization).
const std::vector<std::unique_ptr<DesignObjective>>& Objectives() {
  static const std::vector<std::unique_ptr<DesignObjective>> units = MakeObjectives();
  return units;
}
const std::vector<std::unique_ptr<ConstraintBlock>>& Blocks() {
  static const std::vector<std::unique_ptr<ConstraintBlock>> units = MakeBlocks();
  return units;
}

std::string List(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

}  // namespace

const DesignObjective* FindObjective(const std::string& name) {
  for (const auto& u : Objectives()) {
    if (name == u->name()) return u.get();
  }
  return nullptr;
}

const DesignObjective& ObjectiveNamed(const std::string& name) {
  if (const DesignObjective* o = FindObjective(name)) return *o;
  throw std::invalid_argument("design.method: '" + name + "' is not an optimization method (" +
                              List(ObjectiveNames()) + ")");
}

std::vector<std::string> ObjectiveNames() {
  std::vector<std::string> names;
  for (const auto& u : Objectives()) names.emplace_back(u->name());
  return names;
}

const ConstraintBlock& ConstraintBlockNamed(const std::string& name) {
  for (const auto& u : Blocks()) {
    if (name == u->name()) return *u;
  }
  throw std::invalid_argument("'" + name + "' is not a constraint block (" + List(ConstraintBlockNames()) + ")");
}

std::vector<std::string> ConstraintBlockNames() {
  std::vector<std::string> names;
  for (const auto& u : Blocks()) names.emplace_back(u->name());
  return names;
}

std::vector<std::string> FormulationBlockNames(const FormulationOptions& options) {
  std::vector<std::string> names = ObjectiveNamed(options.objective).blocks();
  names.insert(names.end(), options.constraints.begin(), options.constraints.end());
  return names;
}

std::vector<std::string> FormulationKeys(const DesignObjective& objective, const std::vector<std::string>& extra) {
  std::vector<std::string> keys = {"gain_bound", "constraints"};
  const auto add = [&keys](const std::string& k) {
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  };
  for (const std::string& k : objective.keys()) add(k);
  const std::string epigraph = objective.epigraph_block() ? objective.epigraph_block() : "";
  std::vector<std::string> blocks = objective.blocks();
  blocks.insert(blocks.end(), extra.begin(), extra.end());
  for (const std::string& b : blocks) {
    const ConstraintBlock& block = ConstraintBlockNamed(b);
    const std::vector<std::string> unread = b == epigraph ? block.bound_keys() : std::vector<std::string>{};
    for (const std::string& k : block.keys()) {
      if (std::find(unread.begin(), unread.end(), k) == unread.end()) add(k);
    }
  }
  return keys;
}

bool HoldsAsConstraint(const DesignObjective& objective, const std::string& block) {
  const std::vector<std::string> blocks = objective.blocks();
  if (std::find(blocks.begin(), blocks.end(), block) == blocks.end()) return false;
  return !objective.epigraph_block() || block != objective.epigraph_block();
}

}  // namespace antenna
