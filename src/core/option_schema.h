#ifndef ANTENNA_CORE_OPTION_SCHEMA_H_
#define ANTENNA_CORE_OPTION_SCHEMA_H_

// Options as a declarative schema: one list per options struct names each
// problem-file key with its member, its range, its unit and what it means.
// The struct's IsValid (CheckOptions), the problem-file reader
// (kinds/option_reading.h ReadOptions), the summary's resolved options
// (OptionsJson) and the bounds table of design/inputs.md (OptionTable, held
// to the file by tests/option_schema_test.cc) are all this one list, so a
// bound, its message and its documentation cannot drift apart: the message
// is the comparison itself ("samples: must be between 3 and 20001").
//
// A key whose bound depends on other options (a window's lo < hi, a block's
// key required only with that block) stays in the struct's IsValid beside
// CheckOptions.

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace antenna {

/// The values an option may take: an interval, each end open or closed
/// (an infinite end is open). Integers are always closed intervals.
struct OptionRange {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_open = true, upper_open = true;
  /// What the lower end means when it is a special value ("all cores").
  const char* lower_meaning = nullptr;

  bool Contains(double v) const {
    if (!std::isfinite(v)) return false;
    const bool above = lower_open ? v > lower : v >= lower;
    const bool below = upper_open ? v < upper : v <= upper;
    return above && below;
  }
};

/// [lo, hi], (lo, hi], [lo, hi), (lo, hi).
inline OptionRange Closed(double lo, double hi) { return {lo, hi, false, false}; }
inline OptionRange OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }
inline OptionRange ClosedOpen(double lo, double hi) { return {lo, hi, false, true}; }
inline OptionRange Open(double lo, double hi) { return {lo, hi, true, true}; }

/// A bound as the messages write it: a power of ten beyond 1e3 or below
/// 1e-3 as "1e4", "1e-15"; otherwise the shortest of %g ("0.1", "20001").
std::string FormatBound(double value);
/// "(0, 1e4] s" for a number, "between 1 and 256" for an integer
/// ("between 0 (all cores) and 64" with a lower end's meaning).
std::string RangeText(const OptionRange& range, bool integer, const std::string& unit);
/// The bounds table's cell: a number's range as RangeText, an integer's as
/// "1 .. 256" ("0 (all cores) .. 64").
std::string RangeCell(const OptionRange& range, bool integer, const std::string& unit);

/// One key of an options struct `Options`: a double, an int, or an
/// optional double member (absent: no value, nothing to check or write).
template <class Options>
struct OptionField {
  const char* key = "";              ///< the problem-file key, relative to its section
  double Options::*number = nullptr;  ///< a number [unit] ...
  int Options::*integer = nullptr;    ///< ... or a whole number ...
  std::optional<double> Options::*optional = nullptr;  ///< ... or a number that may be absent
  OptionRange range;
  const char* unit = "";
  const char* meaning = "";  ///< one line: what the option is (the bounds table)

  bool is_integer() const { return integer != nullptr; }
  /// The value `o` holds; none for an absent optional.
  std::optional<double> Value(const Options& o) const {
    if (integer) return static_cast<double>(o.*integer);
    if (optional) return o.*optional;
    return o.*number;
  }
  /// "key: must be in (0, 1e4] s"; what CheckOptions reports.
  std::string Requirement() const {
    return std::string(key) + ": must be " + (integer ? "" : "in ") + RangeText(range, is_integer(), unit);
  }
};

template <class Options>
using OptionSchema = std::vector<OptionField<Options>>;

template <class Options>
OptionField<Options> NumberOption(const char* key, double Options::*member, OptionRange range, const char* unit,
                                  const char* meaning) {
  OptionField<Options> f;
  f.key = key;
  f.number = member;
  f.range = range;
  f.unit = unit;
  f.meaning = meaning;
  return f;
}
/// A number that may be absent (std::optional<double>): checked and written
/// only when present.
template <class Options>
OptionField<Options> OptionalNumberOption(const char* key, std::optional<double> Options::*member, OptionRange range,
                                          const char* unit, const char* meaning) {
  OptionField<Options> f;
  f.key = key;
  f.optional = member;
  f.range = range;
  f.unit = unit;
  f.meaning = meaning;
  return f;
}
/// A whole number in [lo, hi].
template <class Options>
OptionField<Options> IntegerOption(const char* key, int Options::*member, int lo, int hi, const char* meaning,
                                   const char* lower_meaning = nullptr) {
  OptionField<Options> f;
  f.key = key;
  f.integer = member;
  f.range = Closed(lo, hi);
  f.range.lower_meaning = lower_meaning;
  f.meaning = meaning;
  return f;
}

/// The field of `key`, or null.
template <class Options>
const OptionField<Options>* FindOption(const OptionSchema<Options>& schema, const std::string& key) {
  for (const OptionField<Options>& f : schema) {
    if (key == f.key) return &f;
  }
  return nullptr;
}

/// The first field of `options` outside its range, reported as the field's
/// Requirement(); true when every field is inside.
template <class Options>
bool CheckOptions(const OptionSchema<Options>& schema, const Options& options, std::string* error) {
  for (const OptionField<Options>& f : schema) {
    const std::optional<double> v = f.Value(options);
    if (v && !f.range.Contains(*v)) {
      if (error) *error = f.Requirement();
      return false;
    }
  }
  return true;
}

/// The rows of the bounds table for `schema`, keys under `section`
/// ("design."): | `key` | range | default | meaning |, one per field, in
/// schema order, the defaults those of `defaults`; `kind` (" (slew_design)")
/// after the key where two kinds share a section's name.
template <class Options>
std::string OptionTable(const OptionSchema<Options>& schema, const Options& defaults, const std::string& section,
                        const std::string& kind = "") {
  std::string rows;
  for (const OptionField<Options>& f : schema) {
    rows += "| `" + section + f.key + "`" + kind + " | " + RangeCell(f.range, f.is_integer(), f.unit) + " | " +
            (f.Value(defaults) ? FormatBound(*f.Value(defaults)) : std::string("none")) + " | " + f.meaning + " |\n";
  }
  return rows;
}

}  // namespace antenna

#endif  // ANTENNA_CORE_OPTION_SCHEMA_H_
