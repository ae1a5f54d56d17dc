#ifndef ANTENNA_CORE_ENUM_NAMES_H_
#define ANTENNA_CORE_ENUM_NAMES_H_

// One name table per enum: the same spelling in YAML, JSON, CSV and the
// benchmark tables. A table lists every enumerator once with its name.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace antenna {

template <class Enum, std::size_t N>
struct EnumNames {
  std::array<std::pair<Enum, std::string_view>, N> entries;

  /// The enumerator's name; "unknown" for a value outside the table.
  const char* Name(Enum e) const {
    for (const auto& [value, name] : entries)
      if (value == e) return name.data();
    return "unknown";
  }
  /// The enumerator of `name`, if it is in the table.
  std::optional<Enum> Parse(std::string_view name) const {
    for (const auto& [value, n] : entries)
      if (n == name) return value;
    return std::nullopt;
  }
  /// "a, b, c": every name, for error messages.
  std::string List() const {
    std::string out;
    for (const auto& entry : entries) {
      if (!out.empty()) out += ", ";
      out += entry.second;
    }
    return out;
  }
};

}  // namespace antenna

#endif  // ANTENNA_CORE_ENUM_NAMES_H_
