#include "drivers/golden.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "kinds/problem.h"
#include "io/yaml_reader.h"
#include "drivers/run_job.h"

namespace antenna {
namespace {

// A golden file is input: unreadable, malformed JSON (a NaN literal
// included) or a field missing is bad input (ProblemError, exit 2).
nlohmann::json ReadJson(const std::string& file) {
  std::ifstream in(file);
  if (!in) ThrowProblemError(file, 0, "", "cannot read the golden file");
  try {
    nlohmann::json g = nlohmann::json::parse(in);
    if (!g.is_object()) ThrowProblemError(file, 0, "", "not a golden file (expected a JSON object)");
    for (const char* key : {"problem", "gains_report_units", "gain_tolerance_rel"}) {
      if (!g.contains(key)) ThrowProblemError(file, 0, key, "missing required key of a golden file");
    }
    if (!g["problem"].is_string()) ThrowProblemError(file, 0, "problem", "expected the problem file's path");
    return g;
  } catch (const nlohmann::json::exception& e) {
    ThrowProblemError(file, 0, "", std::string("not valid JSON: ") + Printable(e.what(), 160));
  }
}

}  // namespace

std::string GoldenComparison::Table() const {
  std::ostringstream os;
  os << file << (fixed ? " (fixed: the report's printed vector)" : " <- " + problem) << "\n";
  char line[200];
  std::snprintf(line, sizeof line, "  %-22s %16s %16s %12s %12s\n", "component", "golden", "computed",
                "difference", "tolerance");
  os << line;
  for (size_t i = 0; i < golden.size(); ++i) {
    std::snprintf(line, sizeof line, "  %-22s %16.9e %16.9e %12.3e %12.3e %s\n", labels[i].c_str(),
                  golden[i], computed[i], computed[i] - golden[i], tolerance_abs[i],
                  within[i] ? "" : "  <-- changed");
    os << line;
  }
  return os.str();
}

std::vector<GoldenComparison> CheckGolden(const std::string& golden_dir,
                                          const std::string& source_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(golden_dir, ec)) ThrowProblemError(golden_dir, 0, "", "no such directory of golden files");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(golden_dir, ec))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  if (files.empty()) ThrowProblemError(golden_dir, 0, "", "no .json golden files");
  std::sort(files.begin(), files.end());
  std::vector<GoldenComparison> out;
  for (const std::string& file : files) {
    const nlohmann::json g = ReadJson(file);
    GoldenComparison c;
    c.file = file;
    c.problem = g.at("problem").get<std::string>();
    try {
      c.fixed = g.value("fixed", false);
      c.optimized_build_only = g.value("optimized_build_only", false);
      g.at("gains_report_units").get<std::vector<double>>();
      g.at("gain_tolerance_rel").get<double>();
      if (!c.fixed) {
        g.at("eigenvalue_tolerance_abs").get<double>();
        g.at("closed_loop_eigenvalues").get<std::vector<std::vector<double>>>();
      }
    } catch (const nlohmann::json::exception& e) {
      ThrowProblemError(file, 0, "", std::string("a field of the golden file is malformed: ") +
                                         Printable(e.what(), 160));
    }
    const Problem problem = LoadProblem((fs::path(source_dir) / c.problem).string());
    const nlohmann::json summary = RunProblem(problem).summary;
    if (!summary.contains("gains")) {
      throw std::runtime_error(c.problem + ": the design produced no gains (" +
                               summary.value("termination", std::string("?")) + ")");
    }
    c.updated = g;
    const std::vector<double> gains = summary.at("gains").at("report_units").get<std::vector<double>>();
    const std::vector<double> golden_gains = g.at("gains_report_units").get<std::vector<double>>();
    const double rel = g.at("gain_tolerance_rel").get<double>();
    for (size_t i = 0; i < golden_gains.size(); ++i) {
      std::string label = "g";  // not "g" + to_string: GCC 12's -Wrestrict false positive
      label += std::to_string(i + 1);
      c.labels.push_back(label);
      c.golden.push_back(golden_gains[i]);
      c.computed.push_back(gains.at(i));
      c.tolerance_abs.push_back(rel * std::abs(golden_gains[i]));
    }
    if (!c.fixed) {
      c.updated["gains_report_units"] = gains;
      const nlohmann::json eig = summary.at("closed_loop").at("eigenvalues");
      c.updated["closed_loop_eigenvalues"] = eig;
      const double etol = g.at("eigenvalue_tolerance_abs").get<double>();
      const nlohmann::json golden_eig = g.at("closed_loop_eigenvalues");
      for (size_t k = 0; k < golden_eig.size(); ++k) {
        for (int part = 0; part < 2; ++part) {
          c.labels.push_back("lambda" + std::to_string(k + 1) + (part ? ".im" : ".re"));
          c.golden.push_back(golden_eig[k][part].get<double>());
          c.computed.push_back(eig.at(k).at(part).get<double>());
          c.tolerance_abs.push_back(etol);
        }
      }
    }
    for (size_t i = 0; i < c.golden.size(); ++i) {
      const bool ok = std::abs(c.computed[i] - c.golden[i]) <= c.tolerance_abs[i];
      c.within.push_back(ok);
      c.passed = c.passed && ok;
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace antenna
