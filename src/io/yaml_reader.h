#ifndef ANTENNA_IO_YAML_READER_H_
#define ANTENNA_IO_YAML_READER_H_

// Strict reading of YAML maps: every key is accounted for, every error names
// the file, the line and the full key.

#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace antenna {

/// A bad problem file. what() is one line: "FILE:LINE: KEY: PROBLEM".
class ProblemError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Formats and throws a ProblemError.
[[noreturn]] void ThrowProblemError(const std::string& file, int line,
                                    const std::string& key,
                                    const std::string& problem);

/// A YAML map being read. Each accessor marks its key as used;
/// RejectUnknownKeys() then fails on the first key nobody asked for.
class YamlMap {
 public:
  /// `key_path` is the dotted path of this map ("" at the top level).
  YamlMap(const YAML::Node& node, std::string file, std::string key_path);

  bool Has(const std::string& key) const;
  /// The key exists and holds a scalar (not a list or map).
  bool HasScalar(const std::string& key) const;
  int line() const;  ///< 1-based line of the map itself
  const std::string& file() const { return file_; }
  std::string KeyPath(const std::string& key) const;
  int LineOf(const std::string& key) const;  ///< the key's line, or the map's

  double Number(const std::string& key);
  double Number(const std::string& key, double fallback);
  /// A number > 0 (or >= 0), else an error naming the key.
  double Positive(const std::string& key, double fallback);
  double NonNegative(const std::string& key, double fallback);
  int Integer(const std::string& key, int fallback);
  bool Boolean(const std::string& key, bool fallback);
  std::string String(const std::string& key);
  std::string String(const std::string& key, const std::string& fallback);
  /// A string that must be one of `choices` (required, or with a fallback).
  std::string Choice(const std::string& key, const std::vector<std::string>& choices);
  std::string Choice(const std::string& key, const std::vector<std::string>& choices,
                     const std::string& fallback);
  std::vector<double> Numbers(const std::string& key);

  YamlMap Map(const std::string& key);
  std::optional<YamlMap> OptionalMap(const std::string& key);
  /// A sequence of maps; element i has the key path "key[i]".
  std::vector<YamlMap> MapList(const std::string& key);

  /// Fails on the first key that no accessor has read.
  void RejectUnknownKeys() const;

  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const;

 private:
  YAML::Node Get(const std::string& key);

  YAML::Node node_;
  std::string file_;
  std::string key_path_;
  std::set<std::string> used_;
};

/// Loads a file as a YAML map; a parse error becomes a ProblemError.
YamlMap LoadYamlMap(const std::string& file);

}  // namespace antenna

#endif  // ANTENNA_IO_YAML_READER_H_
