#include "kinds/problem.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "io/yaml_reader.h"

namespace antenna {

bool ParsePrinted(const std::string& printed, double* value, double* unit) {
  // Accepts [-]digits[.digits][(e|E)[ ]exponent].
  std::string s;
  for (char c : printed)
    if (!std::isspace(static_cast<unsigned char>(c))) s += c;
  size_t i = 0;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  const size_t mantissa_start = i;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  int decimals = 0;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      ++i;
      ++decimals;
    }
  }
  if (i == mantissa_start) return false;
  int exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    char* end = nullptr;
    exponent = static_cast<int>(std::strtol(s.c_str() + i + 1, &end, 10));
    if (end == s.c_str() + i + 1 || *end != '\0') return false;
  } else if (i != s.size()) {
    return false;
  }
  char* end = nullptr;
  std::string normal = s;
  for (char& c : normal)
    if (c == 'E') c = 'e';
  *value = std::strtod(normal.c_str(), &end);
  if (*end != '\0') return false;
  *unit = std::pow(10.0, exponent - decimals);
  return true;
}

namespace {

void ReadMast(YamlMap& m, MastParameters* p) {
  p->length_m = m.Number("length_m", p->length_m);
  p->mass_per_length_kg_per_m = m.Number("mass_per_length_kg_per_m", p->mass_per_length_kg_per_m);
  p->tip_mass_kg = m.Number("tip_mass_kg", p->tip_mass_kg);
  p->tip_offset_m = m.Number("tip_offset_m", p->tip_offset_m);
  p->length_ratio = m.Number("length_ratio", p->length_ratio);
  p->base_stiffness_Nm_per_rad = m.Number("base_stiffness_Nm_per_rad", p->base_stiffness_Nm_per_rad);
  p->joint_stiffness_Nm_per_rad = m.Number("joint_stiffness_Nm_per_rad", p->joint_stiffness_Nm_per_rad);
  if (m.Has("listing_link_lengths_m")) {
    const std::vector<double> l = m.Numbers("listing_link_lengths_m", 2, "L1, L2 [m]");
    p->listing_link1_length_m = l[0];
    p->listing_link2_length_m = l[1];
  }
  m.RejectUnknownKeys();
}

void ReadAntenna(YamlMap& m, AntennaParameters* p) {
  p->boom_length_m = m.Number("boom_length_m", p->boom_length_m);
  p->boom_mass_kg = m.Number("boom_mass_kg", p->boom_mass_kg);
  p->dish_arm_length_m = m.Number("dish_arm_length_m", p->dish_arm_length_m);
  p->dish_mass_kg = m.Number("dish_mass_kg", p->dish_mass_kg);
  p->dish_stiffness_Nm_per_rad = m.Number("dish_stiffness_Nm_per_rad", p->dish_stiffness_Nm_per_rad);
  m.RejectUnknownKeys();
}

void ReadGimbal(YamlMap& m, GimbalParameters* p) {
  p->stiffness_Nm_per_rad = m.Number("stiffness_Nm_per_rad", p->stiffness_Nm_per_rad);
  p->damping_Nms_per_rad = m.Number("damping_Nms_per_rad", p->damping_Nms_per_rad);
  m.RejectUnknownKeys();
}

PublishedValue ReadPublished(YamlMap& m) {
  PublishedValue v;
  v.line = m.line();
  v.quantity = m.String("quantity");
  v.path = m.String("path");
  if (v.path.empty() || v.path[0] != '/') m.Fail("path", "expected a JSON pointer such as /modes/1/omega_rad_s");
  v.printed = m.String("printed");
  double unit = 0.0;
  if (!ParsePrinted(v.printed, &v.value, &unit)) m.Fail("printed", "expected a number as the report prints it");
  v.tolerance_abs = unit;
  v.checked = m.Boolean("check", true);
  if (m.Has("tolerance_rel")) {
    const double rel = m.Number("tolerance_rel");
    if (!(rel > 0.0 && rel < 1.0)) m.Fail("tolerance_rel", "must be in (0, 1)");
    v.tolerance_abs = rel * std::abs(v.value);
  }
  v.why = m.String("why", "");
  if ((!v.checked || m.Has("tolerance_rel")) && v.why.empty()) {
    m.Fail("why", "a non-default tolerance or an unchecked row needs its reason");
  }
  m.RejectUnknownKeys();
  return v;
}


// Reads the kind's input with the first entry of `Kinds` whose name is
// `kind`; false if none has it.
template <class First, class... Rest>
bool ReadKind(const std::string& kind, YamlMap& top, Problem* p, bool* uses_model) {
  if (kind == First::kName) {
    *uses_model = First::kUsesModel;
    p->input = First::Read(top);
    return true;
  }
  if constexpr (sizeof...(Rest) > 0) {
    return ReadKind<Rest...>(kind, top, p, uses_model);
  } else {
    return false;
  }
}

template <class... Kinds>
bool ReadKindFrom(KindList<Kinds...>, const std::string& kind, YamlMap& top, Problem* p,
                  bool* uses_model) {
  return ReadKind<Kinds...>(kind, top, p, uses_model);
}

template <class... Kinds>
std::vector<std::string> NamesOf(KindList<Kinds...>) {
  return {Kinds::kName...};
}

bool IsValidName(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameLength || name.front() == '/' || name.back() == '/') return false;
  if (name.find("..") != std::string::npos || name.find("//") != std::string::npos) return false;
  for (char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == '/')) return false;
  }
  return name.front() != '.';
}

Problem ReadProblem(YamlMap top, const std::vector<std::string>& overrides) {
  Problem p;
  p.file = top.file();
  p.overrides = overrides;
  const std::string stem = std::filesystem::path(p.file).stem().string();
  p.name = top.String("name", stem);
  if (!IsValidName(p.name)) {
    top.Fail("name", "expected a relative name of letters, digits and - _ . / (at most 200 characters, "
                     "no '..'), such as report-1992/modes-free; got '" + Printable(p.name) + "'");
  }
  p.description = top.String("description", "");
  if (p.description.size() > 10000) top.Fail("description", "longer than 10000 characters");
  const std::string kind = top.Choice("kind", JobKindNames());
  p.plots = top.Boolean("plots", false);
  bool uses_model = false;
  ReadKindFrom(JobKinds{}, kind, top, &p, &uses_model);
  p.uses_model = uses_model;
  if (uses_model) {
    const std::string variant = top.Choice("variant", {"report-1992", "consistent"}, "consistent");
    p.variant = variant == "report-1992" ? ModelVariant::kReport1992 : ModelVariant::kConsistent;
    if (auto model = top.OptionalMap("model")) {
      if (auto m = model->OptionalMap("mast")) ReadMast(*m, &p.system.mast);
      if (auto a = model->OptionalMap("antenna")) ReadAntenna(*a, &p.system.antenna);
      if (auto g = model->OptionalMap("gimbal")) ReadGimbal(*g, &p.system.gimbal);
      model->RejectUnknownKeys();
      Validate(p.system, *model);
      if (p.variant == ModelVariant::kConsistent && p.system.mast.listing_link1_length_m) {
        model->Fail("mast.listing_link_lengths_m",
                    "belongs to the report-1992 variant; the consistent variant takes L1, L2 from length_ratio");
      }
    }
  } else {
    top.Reject("variant", "the " + kind + " job does not use the 4-DOF model (no variant)");
    top.Reject("model", "the " + kind + " job does not use the 4-DOF model (no model section)");
  }
  if (top.Has("published")) {
    std::vector<YamlMap> rows = top.MapList("published");
    if (rows.size() > kMaxPublishedRows) top.Fail("published", "more than 1000 rows");
    for (YamlMap& row : rows) p.published.push_back(ReadPublished(row));
  }
  top.RejectUnknownKeys();
  p.source = std::make_shared<const YamlMap>(top);
  return p;
}

}  // namespace

std::vector<std::string> ProblemFilesIn(const std::string& directory) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(directory, ec)) ThrowProblemError(directory, 0, "", "no such directory");
  if (!fs::is_directory(directory, ec)) ThrowProblemError(directory, 0, "", "is not a directory of problem files");
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(directory, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  if (ec) ThrowProblemError(directory, 0, "", "cannot read the directory: " + ec.message());
  if (files.empty()) ThrowProblemError(directory, 0, "", "no .yaml problem files");
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> JobKindNames() { return NamesOf(JobKinds{}); }

std::string Problem::kind() const { return JobKindNames().at(input.index()); }

void Problem::Fail(const std::string& key, const std::string& problem) const {
  if (source) source->FailWithValue(key, problem);
  ThrowProblemError(file, 0, key, problem);
}

Problem LoadProblem(const std::string& file, const std::vector<std::string>& overrides) {
  return ParseProblem(ReadProblemText(file), file, overrides);
}

Problem ParseProblem(const std::string& text, const std::string& file,
                     const std::vector<std::string>& overrides) {
  Problem p = ReadProblem(ParseYamlMap(text, file, overrides), overrides);
  p.text = text;
  return p;
}

std::string JobId(const Problem& problem) {
  // FNV-1a, 64 bits, over the text and each override (0-separated).
  std::uint64_t h = 0xcbf29ce484222325ull;
  const auto add = [&h](const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
    h = (h ^ 0u) * 0x100000001b3ull;
  };
  add(problem.text);
  for (const std::string& o : problem.overrides) add(o);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace antenna
