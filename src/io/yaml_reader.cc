#include "io/yaml_reader.h"

#include <cmath>
#include <sstream>

namespace antenna {

void ThrowProblemError(const std::string& file, int line, const std::string& key,
                       const std::string& problem) {
  std::ostringstream os;
  os << file << ":" << line << ": " << (key.empty() ? "" : key + ": ") << problem;
  throw ProblemError(os.str());
}

namespace {

std::string Describe(const YAML::Node& n) {
  if (n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "an undefined value";
}

}  // namespace

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string key_path)
    : node_(node), file_(std::move(file)), key_path_(std::move(key_path)) {
  if (!node_.IsMap()) {
    ThrowProblemError(file_, line(), key_path_,
                      "expected a map of keys, found " + Describe(node_));
  }
}

int YamlMap::line() const { return node_.Mark().line + 1; }

bool YamlMap::Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

bool YamlMap::HasScalar(const std::string& key) const {
  return Has(key) && node_[key].IsScalar();
}

std::string YamlMap::KeyPath(const std::string& key) const {
  return key_path_.empty() ? key : key_path_ + "." + key;
}

int YamlMap::LineOf(const std::string& key) const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.Scalar() == key) return it->first.Mark().line + 1;
  }
  return line();
}

void YamlMap::Fail(const std::string& key, const std::string& problem) const {
  ThrowProblemError(file_, LineOf(key), KeyPath(key), problem);
}

YAML::Node YamlMap::Get(const std::string& key) {
  used_.insert(key);
  const YAML::Node n = node_[key];
  if (!n) Fail(key, "missing required key");
  return n;
}

double YamlMap::Number(const std::string& key) {
  const YAML::Node n = Get(key);
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    Fail(key, "expected a number, found " + Describe(n));
  }
  return v;
}

double YamlMap::Number(const std::string& key, double fallback) {
  used_.insert(key);
  return Has(key) ? Number(key) : fallback;
}

double YamlMap::Positive(const std::string& key, double fallback) {
  const double v = Number(key, fallback);
  if (!(v > 0.0)) {
    std::ostringstream os;
    os << "must be positive, got " << v;
    Fail(key, os.str());
  }
  return v;
}

double YamlMap::NonNegative(const std::string& key, double fallback) {
  const double v = Number(key, fallback);
  if (!(v >= 0.0)) {
    std::ostringstream os;
    os << "must be non-negative, got " << v;
    Fail(key, os.str());
  }
  return v;
}

int YamlMap::Integer(const std::string& key, int fallback) {
  used_.insert(key);
  if (!Has(key)) return fallback;
  const YAML::Node n = Get(key);
  int v = 0;
  if (!n.IsScalar() || !YAML::convert<int>::decode(n, v)) {
    Fail(key, "expected a whole number, found " + Describe(n));
  }
  return v;
}

bool YamlMap::Boolean(const std::string& key, bool fallback) {
  used_.insert(key);
  if (!Has(key)) return fallback;
  const YAML::Node n = Get(key);
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    Fail(key, "expected true or false, found " + Describe(n));
  }
  return v;
}

std::string YamlMap::String(const std::string& key) {
  const YAML::Node n = Get(key);
  if (!n.IsScalar()) Fail(key, "expected a string, found " + Describe(n));
  return n.Scalar();
}

std::string YamlMap::String(const std::string& key, const std::string& fallback) {
  used_.insert(key);
  return Has(key) ? String(key) : fallback;
}

std::string YamlMap::Choice(const std::string& key, const std::vector<std::string>& choices,
                            const std::string& fallback) {
  used_.insert(key);
  return Has(key) ? Choice(key, choices) : fallback;
}

std::string YamlMap::Choice(const std::string& key, const std::vector<std::string>& choices) {
  const std::string v = String(key);
  for (const std::string& c : choices)
    if (v == c) return v;
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  Fail(key, "'" + v + "' is not one of: " + list);
}

std::vector<double> YamlMap::Numbers(const std::string& key) {
  const YAML::Node n = Get(key);
  if (!n.IsSequence()) Fail(key, "expected a list of numbers, found " + Describe(n));
  std::vector<double> out;
  for (const YAML::Node& e : n) {
    double v = 0.0;
    if (!e.IsScalar() || !YAML::convert<double>::decode(e, v) || !std::isfinite(v)) {
      Fail(key, "expected a list of numbers, found the element " + Describe(e));
    }
    out.push_back(v);
  }
  return out;
}

YamlMap YamlMap::Map(const std::string& key) {
  const YAML::Node n = Get(key);
  if (!n.IsMap()) Fail(key, "expected a map of keys, found " + Describe(n));
  return YamlMap(n, file_, KeyPath(key));
}

std::optional<YamlMap> YamlMap::OptionalMap(const std::string& key) {
  used_.insert(key);
  if (!Has(key)) return std::nullopt;
  return Map(key);
}

std::vector<YamlMap> YamlMap::MapList(const std::string& key) {
  const YAML::Node n = Get(key);
  if (!n.IsSequence()) Fail(key, "expected a list, found " + Describe(n));
  std::vector<YamlMap> out;
  int i = 0;
  for (const YAML::Node& e : n) {
    const std::string path = KeyPath(key) + "[" + std::to_string(i++) + "]";
    if (!e.IsMap()) {
      ThrowProblemError(file_, e.Mark().line + 1, path,
                        "expected a map of keys, found " + Describe(e));
    }
    out.emplace_back(e, file_, path);
  }
  return out;
}

void YamlMap::RejectUnknownKeys() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (!used_.count(key)) {
      ThrowProblemError(file_, it->first.Mark().line + 1, KeyPath(key), "unknown key");
    }
  }
}

YamlMap LoadYamlMap(const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    ThrowProblemError(file, 0, "", "cannot read the file");
  } catch (const YAML::ParserException& e) {
    ThrowProblemError(file, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  return YamlMap(root, file, "");
}

}  // namespace antenna
