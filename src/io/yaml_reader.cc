#include "io/yaml_reader.h"

#include <algorithm>

#include <sys/stat.h>

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace antenna {

void ThrowProblemError(const std::string& file, int line, const std::string& key,
                       const std::string& problem) {
  std::ostringstream os;
  os << Printable(file, 200);
  if (line > 0) os << ":" << line;
  os << ": " << (key.empty() ? "" : key + ": ") << problem;
  throw ProblemError(os.str());
}

namespace {

// Length of the UTF-8 sequence at s[i], or 0 if it is not valid UTF-8
// (overlong forms, surrogates and code points above U+10FFFF are invalid).
std::size_t Utf8Length(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned cp = 0;
  if (c >= 0xC2 && c <= 0xDF) { n = 2; cp = c & 0x1F; }
  else if (c >= 0xE0 && c <= 0xEF) { n = 3; cp = c & 0x0F; }
  else if (c >= 0xF0 && c <= 0xF4) { n = 4; cp = c & 0x07; }
  else return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (b(i + k) & 0x3F);
  }
  if ((n == 3 && (cp < 0x800 || (cp >= 0xD800 && cp <= 0xDFFF))) || (n == 4 && (cp < 0x10000 || cp > 0x10FFFF))) {
    return 0;
  }
  return n;
}

// The first offset where `text` is not valid UTF-8 or holds a control
// character other than tab and line breaks (C1 controls included); npos if
// none. `*what` says which.
std::size_t FirstBadByte(const std::string& text, std::string* what) {
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') {
      *what = c == 0 ? "a NUL byte" : "a control character";
      return i;
    }
    if (c == 0x7F) {
      *what = "a control character";
      return i;
    }
    const std::size_t n = Utf8Length(text, i);
    if (n == 0) {
      *what = "a byte that is not UTF-8";
      return i;
    }
    if (n == 2 && c == 0xC2 && static_cast<unsigned char>(text[i + 1]) < 0xA0) {
      *what = "a control character";
      return i;
    }
    i += n;
  }
  return std::string::npos;
}

int LineAt(const std::string& text, std::size_t offset) {
  int line = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i)
    if (text[i] == '\n') ++line;
  return line;
}

void CheckText(const std::string& text, const std::string& file, const std::string& where) {
  std::string what;
  const std::size_t bad = FirstBadByte(text, &what);
  if (bad == std::string::npos) return;
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[bad]));
  if (where.empty()) {
    ThrowProblemError(file, LineAt(text, bad), "",
                      "the file holds " + what + " (" + hex + "); problem files are UTF-8 text");
  }
  ThrowProblemError(file, 0, "", where + ": holds " + what + " (" + hex + ")");
}

// A quoted scalar ("90", '90') or a block scalar is a string, never a
// number or a boolean (yaml-cpp tags it "!"; a plain scalar is "?").
bool IsQuoted(const YAML::Node& n) { return n.IsScalar() && n.Tag() == "!"; }

std::string Describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (IsQuoted(n)) return "the quoted string \"" + Printable(n.Scalar()) + "\"";
  if (n.IsScalar()) return "'" + Printable(n.Scalar()) + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "an undefined value";
}

// Every map of the tree: keys are plain scalars and none appears twice.
// Counts nodes so that aliases cannot expand without bound.
void CheckKeys(const YAML::Node& node, const std::string& file, const std::string& path,
               long* budget, int depth) {
  if (--*budget < 0) ThrowProblemError(file, node.Mark().line + 1, path, "too many YAML nodes (aliases expanding?)");
  if (depth > 64) ThrowProblemError(file, node.Mark().line + 1, path, "nested more than 64 levels deep");
  if (const std::string& tag = node.Tag(); !tag.empty() && tag != "?" && tag != "!") {
    ThrowProblemError(file, node.Mark().line + 1, path,
                      "the YAML tag " + Printable(tag) + " is not supported (problem files are plain YAML)");
  }
  if (node.IsMap()) {
    std::map<std::string, int> first_line;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const int line = it->first.Mark().line + 1;
      if (!it->first.IsScalar()) {
        ThrowProblemError(file, line, path, "a key must be a plain name, found " + Describe(it->first));
      }
      const std::string key = it->first.Scalar();
      const std::string key_path = path.empty() ? key : path + "." + key;
      const auto [pos, inserted] = first_line.emplace(key, line);
      if (!inserted) {
        ThrowProblemError(file, line, key_path,
                          "duplicate key (first at line " + std::to_string(pos->second) + ")");
      }
      CheckKeys(it->second, file, key_path, budget, depth + 1);
    }
  } else if (node.IsSequence()) {
    int i = 0;
    for (const YAML::Node& e : node) {
      CheckKeys(e, file, path + "[" + std::to_string(i++) + "]", budget, depth + 1);
    }
  }
}

// The line where flow collections ([ and {) nest more than `limit` deep, or
// 0. yaml-cpp's parser recurses once per level and reports only "bad file"
// past its own limit, so the depth is measured on the text first (quoted
// strings and comments skipped).
int FlowTooDeep(const std::string& text, int limit) {
  int depth = 0, line = 1;
  char quote = 0;
  bool comment = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      comment = false;
      if (quote == 0) continue;
    }
    if (comment) continue;
    if (quote) {
      if (quote == '"' && c == '\\') {
        ++i;
      } else if (c == quote) {
        quote = 0;
      }
      continue;
    }
    if ((c == '"' || c == '\'') && (i == 0 || std::strchr(" \t[{,:\n", text[i - 1]))) {
      quote = c;
    } else if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n')) {
      comment = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return line;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return 0;
}

// The line of a second YAML document in `text` (a "---" marker after
// content, or content after a "..." end marker), or 0. yaml-cpp 0.7's
// LoadAll loops forever on some malformed texts (found by the fuzz target),
// so documents are found by their markers: a line starting "---" or "..."
// is always a document marker at column 0.
int SecondDocumentLine(const std::string& text) {
  bool content = false, ended = false;
  int line_number = 0;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    ++line_number;
    start = end + 1;
    const bool marker = (line.rfind("---", 0) == 0 || line.rfind("...", 0) == 0) &&
                        (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
    if (marker) {
      if (content && line.rfind("---", 0) == 0) return line_number;
      if (line.rfind("...", 0) == 0) ended = content;
      continue;
    }
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#' || (line[0] == '%' && !content)) continue;
    if (ended) return line_number;
    content = true;
  }
  return 0;
}

// Edit distance, for "did you mean".
std::size_t Distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

bool IsKeyName(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

}  // namespace

std::string Printable(const std::string& text, std::size_t max_chars) {
  std::string out;
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size();) {
    if (chars == max_chars) return out + "...";
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t n = Utf8Length(text, i);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
      ++i;
    } else if (n > 1 && !(n == 2 && c == 0xC2 && static_cast<unsigned char>(text[i + 1]) < 0xA0)) {
      out.append(text, i, n);
      i += n;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
      ++i;
    }
    ++chars;
  }
  return out;
}

YamlMap::YamlMap(const YAML::Node& node, std::shared_ptr<const YamlOrigin> origin,
                 std::string key_path)
    : node_(node), origin_(std::move(origin)), key_path_(std::move(key_path)) {
  if (!node_.IsMap()) {
    ThrowProblemError(file(), line(), key_path_, "expected a map of keys, found " + Describe(node_));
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

int YamlMap::LineOf(const std::string& dotted) const {
  int line = this->line();
  NodeAt(dotted, &line);
  return line;
}

YAML::Node YamlMap::NodeAt(const std::string& dotted, int* line_out) const {
  YAML::Node current = node_;
  int line = this->line();
  std::size_t start = 0;
  const YAML::Node none(YAML::NodeType::Undefined);  // a default Node() is a defined null
  const auto done = [&](const YAML::Node& n) {
    if (line_out) *line_out = line;
    return n;
  };
  while (start <= dotted.size()) {
    const std::size_t dot = dotted.find('.', start);
    std::string key = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    // "key[i]": element i of the list under key.
    long index = -1;
    if (const std::size_t open = key.find('['); open != std::string::npos && key.back() == ']') {
      index = std::strtol(key.c_str() + open + 1, nullptr, 10);
      key.resize(open);
    }
    if (!current.IsMap()) return done(none);
    bool found = false;
    for (auto it = current.begin(); it != current.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == key) {
        line = it->first.Mark().line + 1;
        YAML::Node next = it->second;
        if (index >= 0 && next.IsSequence() && index < static_cast<long>(next.size())) {
          YAML::Node element = next[static_cast<std::size_t>(index)];
          line = element.Mark().line + 1;
          next.reset(element);
        }
        current.reset(next);
        found = true;
        break;
      }
    }
    if (!found) return done(none);
    if (dot == std::string::npos) return done(current);
    start = dot + 1;
  }
  return done(none);
}

void YamlMap::Fail(const std::string& key, const std::string& problem) const {
  const std::string path = KeyPath(key);
  // The override that set the value is the last one at the key or at a map
  // around it (a later one replaced what an earlier one wrote); failing
  // that, the last one below it (an error at a map on the way).
  const auto& overrides = origin_->overrides;
  const auto named = [&](const std::string& text) {
    ThrowProblemError(file(), 0, "", "--set " + Printable(text, 80) + ": " + path + ": " + problem);
  };
  for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
    const std::string& overridden = it->first;
    if (path == overridden || path.rfind(overridden + ".", 0) == 0 || path.rfind(overridden + "[", 0) == 0) {
      named(it->second);
    }
  }
  for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
    if (it->first.rfind(path + ".", 0) == 0) named(it->second);
  }
  ThrowProblemError(file(), LineOf(key), path, problem);
}

namespace {

// A message that already shows the value `found` it judged: it says so
// ("..., found 999 + 2 = 1001", "a seed ..., found -1", the model's "must
// be in [0, 1e+10] Nm s/rad, got -1"), or holds a value that is not a
// number ("include_nominal false"). A number in the text is not the value:
// a bound's text is numbers, and "(found 0)" belongs after "between 1 and
// 1000" although "1000" holds a 0.
bool ShowsTheValue(const std::string& problem, const std::string& found) {
  if (problem.find("found ") != std::string::npos || problem.find(", got ") != std::string::npos) return true;
  char* end = nullptr;
  std::strtod(found.c_str(), &end);
  const bool number = end != found.c_str() && *end == '\0';
  return !number && problem.find(found) != std::string::npos;
}

}  // namespace

void YamlMap::FailWithValue(const std::string& key, std::string problem) const {
  // The value as written, so that a bound's message shows what failed.
  std::string found;
  const YAML::Node n = NodeAt(key, nullptr);
  if (n.IsDefined() && n.IsScalar()) {
    found = Printable(n.Scalar());
  } else if (n.IsDefined() && n.IsSequence() && n.size() <= 12) {
    for (const YAML::Node& e : n) {
      if (!e.IsScalar()) {
        found.clear();
        break;
      }
      found += (found.empty() ? "[" : ", ") + Printable(e.Scalar(), 24);
    }
    if (!found.empty()) found += "]";
  }
  if (!n.IsDefined()) {
    // A default the user never wrote: say which key to add.
    problem += " (" + KeyPath(key) + " is not in the file: its default fails; add the key with a value that fits)";
  } else if (!found.empty() && !ShowsTheValue(problem, found)) {
    problem += " (found " + found + ")";
  }
  Fail(key, problem);
}

void YamlMap::FailValidation(const std::string& message) const {
  const std::size_t colon = message.find(": ");
  if (colon != std::string::npos) {
    const std::string key = message.substr(0, colon);
    bool plain = !key.empty();
    for (char c : key) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '[' || c == ']')) {
        plain = false;
      }
    }
    if (plain) FailWithValue(key, message.substr(colon + 2));
  }
  ThrowProblemError(file(), line(), key_path_, message);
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
  if (!n.IsScalar() || IsQuoted(n) || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    Fail(key, "expected a finite number, found " + Describe(n));
  }
  return v;
}

double YamlMap::Number(const std::string& key, double fallback) {
  used_.insert(key);
  return Has(key) ? Number(key) : fallback;
}

int YamlMap::Integer(const std::string& key, int fallback) {
  used_.insert(key);
  if (!Has(key)) return fallback;
  const YAML::Node n = Get(key);
  double v = 0.0;
  if (!n.IsScalar() || IsQuoted(n) || !YAML::convert<double>::decode(n, v) || !std::isfinite(v) ||
      v != std::floor(v)) {
    Fail(key, "expected a whole number, found " + Describe(n));
  }
  if (std::abs(v) > static_cast<double>(INT_MAX)) {
    Fail(key, "the number " + Printable(n.Scalar()) + " is out of range");
  }
  return static_cast<int>(v);
}

std::uint32_t YamlMap::Seed(const std::string& key, std::uint32_t fallback) {
  const int seed = Integer(key, static_cast<int>(std::min<std::uint32_t>(fallback, INT_MAX)));
  if (seed < 0) Fail(key, "a seed must be a whole number in [0, 2^31 - 1], found " + std::to_string(seed));
  return static_cast<std::uint32_t>(seed);
}

bool YamlMap::Boolean(const std::string& key, bool fallback) {
  used_.insert(key);
  if (!Has(key)) return fallback;
  const YAML::Node n = Get(key);
  bool v = false;
  if (!n.IsScalar() || IsQuoted(n) || !YAML::convert<bool>::decode(n, v)) {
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
  Fail(key, "'" + Printable(v) + "' is not one of: " + list);
}

std::vector<std::string> YamlMap::Choices(const std::string& key, const std::vector<std::string>& choices) {
  const YAML::Node n = Get(key);
  if (!n.IsSequence()) Fail(key, "expected a list, found " + Describe(n));
  if (n.size() > kMaxListLength) Fail(key, "more than " + std::to_string(kMaxListLength) + " entries");
  std::string all;
  for (const std::string& c : choices) all += (all.empty() ? "" : ", ") + c;
  std::vector<std::string> out;
  for (const YAML::Node& e : n) {
    if (!e.IsScalar()) Fail(key, "expected a list of names, found the element " + Describe(e));
    if (std::find(choices.begin(), choices.end(), e.Scalar()) == choices.end())
      Fail(key, "'" + e.Scalar() + "' is not one of: " + all);
    out.push_back(e.Scalar());
  }
  return out;
}

std::vector<double> YamlMap::Numbers(const std::string& key) {
  const YAML::Node n = Get(key);
  if (!n.IsSequence()) Fail(key, "expected a list of numbers, found " + Describe(n));
  if (n.size() > kMaxListLength) {
    Fail(key, "more than " + std::to_string(kMaxListLength) + " numbers");
  }
  std::vector<double> out;
  for (const YAML::Node& e : n) {
    double v = 0.0;
    if (!e.IsScalar() || IsQuoted(e) || !YAML::convert<double>::decode(e, v) || !std::isfinite(v)) {
      Fail(key, "expected a list of finite numbers, found the element " + Describe(e));
    }
    out.push_back(v);
  }
  return out;
}

std::vector<double> YamlMap::Numbers(const std::string& key, std::size_t count,
                                     const std::string& what) {
  std::vector<double> v = Numbers(key);
  if (v.size() != count) {
    Fail(key, "expected " + std::to_string(count) + " numbers (" + what + "), got " +
                  std::to_string(v.size()));
  }
  return v;
}

YamlMap YamlMap::Map(const std::string& key) {
  const YAML::Node n = Get(key);
  if (!n.IsMap()) Fail(key, "expected a map of keys, found " + Describe(n));
  return YamlMap(n, origin_, KeyPath(key));
}

std::optional<YamlMap> YamlMap::OptionalMap(const std::string& key) {
  used_.insert(key);
  if (!Has(key)) return std::nullopt;
  return Map(key);
}

std::vector<YamlMap> YamlMap::MapList(const std::string& key) {
  const YAML::Node n = Get(key);
  if (!n.IsSequence()) Fail(key, "expected a list, found " + Describe(n));
  if (n.size() > kMaxListLength) Fail(key, "more than " + std::to_string(kMaxListLength) + " entries");
  std::vector<YamlMap> out;
  int i = 0;
  for (const YAML::Node& e : n) {
    const std::string path = KeyPath(key) + "[" + std::to_string(i++) + "]";
    if (!e.IsMap()) {
      ThrowProblemError(file(), e.Mark().line + 1, path, "expected a map of keys, found " + Describe(e));
    }
    out.emplace_back(e, origin_, path);
  }
  return out;
}

void YamlMap::RejectUnknownKeys() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (used_.count(key)) continue;
    std::string nearest, allowed;
    std::size_t best = std::string::npos;
    for (const std::string& k : used_) {
      allowed += (allowed.empty() ? "" : ", ") + k;
      const std::size_t d = Distance(key, k);
      if (d < best) {
        best = d;
        nearest = k;
      }
    }
    if (used_.empty()) Fail(key, "unknown key (no keys are read here)");
    // A near miss: at most a third of the letters differ (and at most 3).
    const bool near = best <= std::min<std::size_t>(3, std::max<std::size_t>(1, key.size() / 3));
    if (allowed.size() > 240) allowed = allowed.substr(0, 240) + "...";
    Fail(key, std::string("unknown key") + (near ? "; did you mean " + nearest + "?" : "") + " (keys here: " +
                  allowed + ")");
  }
}

void YamlMap::Reject(const std::string& key, const std::string& why) const {
  if (Has(key)) Fail(key, why);
}

YamlMap ParseYamlMap(const std::string& text, const std::string& file,
                     const std::vector<std::string>& overrides) {
  if (text.size() > kMaxProblemFileBytes) {
    ThrowProblemError(file, 0, "", "larger than " + std::to_string(kMaxProblemFileBytes) + " bytes");
  }
  CheckText(text, file, "");
  // One document, flow collections at most 64 deep.
  if (const int line = SecondDocumentLine(text)) {
    ThrowProblemError(file, line, "", "a second YAML document; a problem file holds one");
  }
  if (const int line = FlowTooDeep(text, 64)) ThrowProblemError(file, line, "", "nested more than 64 levels deep");
  std::vector<YAML::Node> documents;
  try {
    documents.push_back(YAML::Load(text));
  } catch (const YAML::ParserException& e) {
    ThrowProblemError(file, e.mark.line + 1, "", "YAML syntax error: " + Printable(e.msg, 120));
  } catch (const YAML::Exception& e) {
    ThrowProblemError(file, e.mark.line + 1, "", "YAML error: " + Printable(e.msg, 120));
  }
  YAML::Node root = documents.front();
  long budget = 1000000;
  CheckKeys(root, file, "", &budget, 0);
  auto origin = std::make_shared<YamlOrigin>();
  origin->file = file;
  if (root.IsMap()) {
    for (const std::string& item : overrides) {
      const std::string shown = "--set " + Printable(item, 80);
      CheckText(item, file, shown);
      const std::size_t eq = item.find('=');
      if (eq == std::string::npos) ThrowProblemError(file, 0, "", shown + ": expected path.to.key=value");
      const std::string path = item.substr(0, eq), value_text = item.substr(eq + 1);
      std::vector<std::string> keys;
      for (std::size_t start = 0;;) {
        const std::size_t dot = path.find('.', start);
        keys.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
        if (dot == std::string::npos) break;
        start = dot + 1;
      }
      for (const std::string& k : keys) {
        if (!IsKeyName(k)) ThrowProblemError(file, 0, "", shown + ": '" + Printable(k) + "' is not a key name");
      }
      if (SecondDocumentLine(value_text)) {
        ThrowProblemError(file, 0, "", shown + ": the value holds a second YAML document; give one value");
      }
      if (FlowTooDeep(value_text, 64)) ThrowProblemError(file, 0, "", shown + ": nested more than 64 levels deep");
      YAML::Node value;
      try {
        value = YAML::Load(value_text);
      } catch (const YAML::Exception& e) {
        ThrowProblemError(file, 0, "", shown + ": YAML syntax error in the value: " + Printable(e.msg, 120));
      }
      long value_budget = 100000;
      try {
        CheckKeys(value, file, path, &value_budget, 0);
      } catch (const ProblemError& e) {
        // Named by the override, not by a line of the file.
        std::string m = e.what();
        const std::string prefix = Printable(file, 200);
        if (m.rfind(prefix, 0) == 0) {
          m = m.substr(prefix.size());
          const std::size_t c = m.find(": ");
          if (c != std::string::npos) m = m.substr(c + 2);
        }
        ThrowProblemError(file, 0, "", shown + ": " + m);
      }
      YAML::Node current = root;
      for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
        YAML::Node next = current[keys[i]];
        if (!next.IsDefined() || next.IsNull()) {
          current[keys[i]] = YAML::Node(YAML::NodeType::Map);
          next = current[keys[i]];
        } else if (!next.IsMap()) {
          ThrowProblemError(file, 0, "", shown + ": " + keys[i] + " is not a map");
        }
        current.reset(next);
      }
      current[keys.back()] = value;
      origin->overrides.emplace_back(path, item);
    }
  }
  return YamlMap(root, origin, "");
}

std::string ReadProblemText(const std::string& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) {
    ThrowProblemError(file, 0, "", std::string("cannot read the problem file: ") + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) ThrowProblemError(file, 0, "", "is a directory, expected a problem file");
  if (!S_ISREG(st.st_mode)) ThrowProblemError(file, 0, "", "is not a regular file");
  if (static_cast<std::size_t>(st.st_size) > kMaxProblemFileBytes) {
    ThrowProblemError(file, 0, "", "larger than " + std::to_string(kMaxProblemFileBytes) + " bytes");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) ThrowProblemError(file, 0, "", std::string("cannot read the problem file: ") + std::strerror(errno));
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxProblemFileBytes) {
      ThrowProblemError(file, 0, "", "larger than " + std::to_string(kMaxProblemFileBytes) + " bytes");
    }
  }
  return text;
}

YamlMap LoadYamlMap(const std::string& file, const std::vector<std::string>& overrides) {
  return ParseYamlMap(ReadProblemText(file), file, overrides);
}

}  // namespace antenna
