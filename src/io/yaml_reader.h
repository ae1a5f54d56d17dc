#ifndef ANTENNA_IO_YAML_READER_H_
#define ANTENNA_IO_YAML_READER_H_

// Strict reading of YAML maps: every key is accounted for, every error names
// the file, the line and the full key (design/inputs.md).
//
// Before any key is read the whole text is checked: at most
// kMaxProblemFileBytes, valid UTF-8 without control characters (tab and
// line breaks excepted), one YAML document, no key twice in one map (the
// error names both lines). `--set` overrides are applied to the parsed tree;
// an error in an overridden value names the override instead of a line.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace antenna {

/// Problem files larger than this are rejected before parsing.
inline constexpr std::size_t kMaxProblemFileBytes = 1 << 20;  // 1 MiB
/// Lists (numbers or maps) longer than this are rejected.
inline constexpr std::size_t kMaxListLength = 10000;

/// A bad problem file. what() is one line: "FILE:LINE: KEY: PROBLEM".
class ProblemError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Formats and throws a ProblemError. line <= 0: the file as a whole
/// ("FILE: PROBLEM").
[[noreturn]] void ThrowProblemError(const std::string& file, int line,
                                    const std::string& key,
                                    const std::string& problem);

/// A text made safe to echo in a one-line message: at most `max_chars`
/// characters, anything but printable ASCII and valid UTF-8 as \xNN.
std::string Printable(const std::string& text, std::size_t max_chars = 40);

/// Where the values of a parsed file came from (shared by its YamlMaps).
struct YamlOrigin {
  std::string file;
  /// key path -> the override "path=value" that set it.
  std::vector<std::pair<std::string, std::string>> overrides;
};

/// A YAML map being read. Each accessor marks its key as used;
/// RejectUnknownKeys() then fails on the first key nobody asked for.
class YamlMap {
 public:
  /// `key_path` is the dotted path of this map ("" at the top level).
  YamlMap(const YAML::Node& node, std::shared_ptr<const YamlOrigin> origin,
          std::string key_path);

  bool Has(const std::string& key) const;
  /// The key exists and holds a scalar (not a list or map).
  bool HasScalar(const std::string& key) const;
  int line() const;  ///< 1-based line of the map itself
  const std::string& file() const { return origin_->file; }
  const std::string& key_path() const { return key_path_; }
  std::string KeyPath(const std::string& key) const;
  /// The line of `key` (a dotted path below this map allowed), or of the
  /// deepest map on the way that exists.
  int LineOf(const std::string& key) const;

  double Number(const std::string& key);
  double Number(const std::string& key, double fallback);
  /// A whole number in int range (1e3 and 1000 both read as 1000).
  int Integer(const std::string& key, int fallback);
  bool Boolean(const std::string& key, bool fallback);
  /// A random seed: a whole number in [0, 2^31 - 1] (every seed key).
  std::uint32_t Seed(const std::string& key, std::uint32_t fallback);
  std::string String(const std::string& key);
  std::string String(const std::string& key, const std::string& fallback);
  /// A string that must be one of `choices` (required, or with a fallback).
  std::string Choice(const std::string& key, const std::vector<std::string>& choices);
  std::string Choice(const std::string& key, const std::vector<std::string>& choices,
                     const std::string& fallback);
  /// A list of at most kMaxListLength strings, each one of `choices`.
  std::vector<std::string> Choices(const std::string& key, const std::vector<std::string>& choices);
  /// A list of at most kMaxListLength numbers.
  std::vector<double> Numbers(const std::string& key);
  /// Exactly `count` numbers; `what` says what they are in the message.
  std::vector<double> Numbers(const std::string& key, std::size_t count, const std::string& what);

  YamlMap Map(const std::string& key);
  std::optional<YamlMap> OptionalMap(const std::string& key);
  /// A sequence of at most kMaxListLength maps; element i is "key[i]".
  std::vector<YamlMap> MapList(const std::string& key);

  /// Fails on the first key that no accessor has read.
  void RejectUnknownKeys() const;
  /// Fails on `key` if present: it belongs to another method or kind.
  void Reject(const std::string& key, const std::string& why) const;

  /// Throws the ProblemError for `key` (a dotted path below this map
  /// allowed) at its line, or at its override.
  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const;
  /// Fail, with the value as written appended to `problem` ("(found 7)"),
  /// or, for a key the file does not have, the note that its default
  /// fails and the key must be added.
  [[noreturn]] void FailWithValue(const std::string& key, std::string problem) const;
  /// An IsValid() message "key: problem" (key relative to this map, dotted
  /// below it) as a ProblemError at that key; a message without a known key
  /// is reported at this map.
  [[noreturn]] void FailValidation(const std::string& message) const;

 private:
  YAML::Node Get(const std::string& key);
  /// The node at `dotted` (a path below this map, "key[i]" for a list's
  /// element; an invalid node if absent) and the line of the deepest part
  /// of the path that exists.
  YAML::Node NodeAt(const std::string& dotted, int* line) const;

  YAML::Node node_;
  std::shared_ptr<const YamlOrigin> origin_;
  std::string key_path_;
  std::set<std::string> used_;
};

/// Checks an options or parameter struct with its IsValid and reports a
/// failure at the key it names inside `map`.
template <class T>
void Validate(const T& value, const YamlMap& map) {
  std::string error;
  if (!value.IsValid(&error)) map.FailValidation(error);
}

/// Reads a file (a directory, a missing or unreadable file, and one larger
/// than kMaxProblemFileBytes are errors) and parses it with ParseYamlMap.
YamlMap LoadYamlMap(const std::string& file, const std::vector<std::string>& overrides = {});
/// The text of a problem file, with LoadYamlMap's checks (ProblemError).
std::string ReadProblemText(const std::string& file);

/// Parses `text` as one YAML map, with the checks above, then applies
/// `overrides` ("path.to.key=value", value in YAML flow syntax; missing
/// maps on the path are created). `file` names the text in errors.
YamlMap ParseYamlMap(const std::string& text, const std::string& file,
                     const std::vector<std::string>& overrides = {});

}  // namespace antenna

#endif  // ANTENNA_IO_YAML_READER_H_
