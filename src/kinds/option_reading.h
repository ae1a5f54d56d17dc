#ifndef ANTENNA_KINDS_OPTION_READING_H_
#define ANTENNA_KINDS_OPTION_READING_H_

// The problem-file side of an options schema (core/option_schema.h): every
// field read from one YAML map by its key and type, and written back into
// the summary with its resolved value (defaults included). Ranges are the
// struct's IsValid (CheckOptions over the same schema).

#include <algorithm>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/option_schema.h"
#include "io/yaml_reader.h"

namespace antenna {

/// Reads every field of `schema` that `map` has (a number, or a whole
/// number for an integer field) into `options`; an absent key keeps its
/// default. The keys count as used for RejectUnknownKeys.
template <class Options>
void ReadOptions(YamlMap& map, const OptionSchema<Options>& schema, Options* options) {
  for (const OptionField<Options>& f : schema) {
    if (f.integer) {
      options->*f.integer = map.Integer(f.key, options->*f.integer);
    } else if (f.optional) {
      // Read (and so counted as used) whether or not the file has it: an
      // unknown key beside it is told the keys of this map.
      const bool given = map.Has(f.key);
      const double value = map.Number(f.key, 0.0);
      if (given) options->*f.optional = value;
    } else {
      options->*f.number = map.Number(f.key, options->*f.number);
    }
  }
}

/// {key: value} for every field of `schema` (`keys` non-null: only those it
/// lists), the values as `options` holds them (an absent optional: no key).
template <class Options>
nlohmann::json OptionsJson(const OptionSchema<Options>& schema, const Options& options,
                           const std::vector<std::string>* keys = nullptr) {
  nlohmann::json out = nlohmann::json::object();
  for (const OptionField<Options>& f : schema) {
    if (keys && std::find(keys->begin(), keys->end(), f.key) == keys->end()) continue;
    if (f.integer) {
      out[f.key] = options.*f.integer;
    } else if (f.optional) {
      if (options.*f.optional) out[f.key] = *(options.*f.optional);
    } else {
      out[f.key] = options.*f.number;
    }
  }
  return out;
}

}  // namespace antenna

#endif  // ANTENNA_KINDS_OPTION_READING_H_
