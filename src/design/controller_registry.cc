#include "design/controller_registry.h"

#include <algorithm>
#include <stdexcept>

namespace antenna {
namespace {

struct StructureEntry {
  const char* name;
  std::vector<std::string> keys;
  GainStructure (*make)(const ControllerOptions&, double);
};

// One line per structure.
const std::vector<StructureEntry>& Structures() {
  static const std::vector<StructureEntry> table = {
      {"state_feedback", {}, MakeStateFeedbackStructure},
      {"measured_states", {"measured_states"}, MakeMeasuredStatesStructure},
  };
  return table;
}

const StructureEntry* Find(const std::string& name) {
  for (const StructureEntry& e : Structures()) {
    if (name == e.name) return &e;
  }
  return nullptr;
}

}  // namespace

std::vector<std::string> ControllerStructureNames() {
  std::vector<std::string> names;
  for (const StructureEntry& e : Structures()) names.emplace_back(e.name);
  return names;
}

std::vector<std::string> ControllerStructureKeys(const std::string& name) {
  const StructureEntry* e = Find(name);
  return e ? e->keys : std::vector<std::string>{};
}

std::vector<std::string> AllControllerStructureKeys() {
  std::vector<std::string> keys;
  for (const StructureEntry& e : Structures()) {
    for (const std::string& k : e.keys) {
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
    }
  }
  return keys;
}

GainStructure MakeControllerStructure(const ControllerOptions& options, double normalization_kgm2) {
  const StructureEntry* e = Find(options.structure);
  if (!e) {
    std::string list;
    for (const std::string& n : ControllerStructureNames()) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument("controller: '" + options.structure + "' is not a controller structure (" + list +
                                ")");
  }
  return e->make(options, normalization_kgm2);
}

bool ControllerOptions::IsValid(std::string* error) const {
  // The roll-off's own key first (GainStructure's message would name the structure).
  const double w = measurement_filter_rad_s;
  if (!(w == 0.0 || (w > 0.0 && w <= 1e4))) {
    if (error) *error = "measurement_filter_rad_s: must be 0 (none) or in (0, 1e4] rad/s";
    return false;
  }
  try {
    MakeControllerStructure(*this, 1.0);
  } catch (const std::invalid_argument& e) {
    if (error) *error = e.what();
    return false;
  }
  return true;
}

}  // namespace antenna
