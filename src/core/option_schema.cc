#include "core/option_schema.h"

#include <cstdio>

namespace antenna {

std::string FormatBound(double value) {
  if (std::isinf(value)) return value > 0 ? "infinity" : "-infinity";
  const double magnitude = std::abs(value);
  if (magnitude > 0.0) {
    const double exponent = std::round(std::log10(magnitude));
    if ((exponent > 3 || exponent < -3) && magnitude == std::pow(10.0, exponent)) {
      return std::string(value < 0 ? "-" : "") + "1e" + std::to_string(static_cast<int>(exponent));
    }
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

namespace {

std::string LowerEnd(const OptionRange& range) {
  std::string text = FormatBound(range.lower);
  if (range.lower_meaning) text += std::string(" (") + range.lower_meaning + ")";
  return text;
}

}  // namespace

std::string RangeText(const OptionRange& range, bool integer, const std::string& unit) {
  if (integer) return "between " + LowerEnd(range) + " and " + FormatBound(range.upper);
  std::string text = std::string(range.lower_open ? "(" : "[") + LowerEnd(range) + ", " + FormatBound(range.upper) +
                     (range.upper_open ? ")" : "]");
  if (!unit.empty()) text += " " + unit;
  return text;
}

std::string RangeCell(const OptionRange& range, bool integer, const std::string& unit) {
  if (integer) return LowerEnd(range) + " .. " + FormatBound(range.upper);
  return RangeText(range, false, unit);
}

}  // namespace antenna
