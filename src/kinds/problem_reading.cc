#include "kinds/problem_reading.h"

#include "kinds/option_reading.h"

#include <numbers>
#include <vector>

namespace antenna {

IntegratorOptions ReadIntegrator(YamlMap& top) {
  IntegratorOptions o;
  std::optional<YamlMap> m = top.OptionalMap("integrator");
  if (!m) return o;
  std::vector<std::string> methods;
  for (const auto& entry : kIntegratorMethodNames.entries) methods.emplace_back(entry.second);
  o.method = *kIntegratorMethodNames.Parse(m->Choice("method", methods, ToString(o.method)));
  ReadOptions(*m, IntegratorOptionSchema(), &o);
  m->RejectUnknownKeys();
  Validate(o, *m);
  return o;
}

State ReadState(YamlMap& m, const std::string& key) {
  const std::vector<double> v = m.Numbers(key, 8, "th1..th4 [rad], th1'..th4' [rad/s]");
  State x{};
  std::copy(v.begin(), v.end(), x.begin());
  return x;
}

Vector8d ReadGains(YamlMap& m, const std::string& key) {
  const std::vector<double> v = m.Numbers(key, 8, "gains on th1..th4, th1'..th4'");
  return Vector8d(v.data());
}

double ReadAngleDeg(YamlMap& m, const std::string& key, double fallback_deg) {
  return m.Number(key, fallback_deg) * std::numbers::pi / 180.0;
}

}  // namespace antenna
