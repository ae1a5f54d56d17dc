#include "analysis/settling.h"

#include <algorithm>
#include <cmath>

namespace antenna {

double SettlingTime(const std::vector<double>& t, const std::vector<double>& y, double fraction) {
  double peak = 0.0;
  for (double v : y) peak = std::max(peak, std::abs(v));
  if (peak == 0.0) return t.empty() ? -1.0 : t.front();
  const double band = fraction * peak;
  if (std::abs(y.back()) >= band) return -1.0;
  for (size_t i = y.size(); i-- > 0;) {
    if (std::abs(y[i]) >= band) return t[i + 1];
  }
  return t.front();
}

std::optional<double> TimeToQuiet(const std::vector<double>& t, const std::vector<double>& e, double band) {
  if (t.empty() || std::abs(e.back()) > band) return std::nullopt;
  size_t first = t.size() - 1;
  while (first > 0 && std::abs(e[first - 1]) <= band) --first;
  return t[first];
}

}  // namespace antenna
