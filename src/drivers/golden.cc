#include "drivers/golden.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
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
    static const char* const kKeys[] = {"problem", "overrides", "fixed", "gains_report_units", "gain_tolerance_rel",
                                        "closed_loop_eigenvalues", "eigenvalue_tolerance_abs", "why"};
    for (const auto& item : g.items()) {
      if (std::find_if(std::begin(kKeys), std::end(kKeys), [&](const char* k) { return item.key() == k; }) ==
          std::end(kKeys)) {
        ThrowProblemError(file, 0, Printable(item.key(), 80),
                          "unknown key of a golden file (keys: problem, overrides, fixed, gains_report_units, "
                          "gain_tolerance_rel, closed_loop_eigenvalues, eigenvalue_tolerance_abs, why)");
      }
    }
    if (!g["problem"].is_string()) ThrowProblemError(file, 0, "problem", "expected the problem file's path");
    return g;
  } catch (const nlohmann::json::exception& e) {
    ThrowProblemError(file, 0, "", std::string("not valid JSON: ") + Printable(e.what(), 160));
  }
}

// The Hungarian method (shortest augmenting paths with potentials) on an
// n x m cost matrix, n <= m: the column of each row.
std::vector<int> MinimumCostAssignment(const std::vector<std::vector<double>>& cost, size_t m) {
  const size_t n = cost.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<size_t> p(m + 1, 0), way(m + 1, 0);
  for (size_t i = 1; i <= n; ++i) {
    p[0] = i;
    size_t j0 = 0;
    std::vector<double> minv(m + 1, inf);
    std::vector<bool> used(m + 1, false);
    do {
      used[j0] = true;
      const size_t i0 = p[j0];
      double delta = inf;
      size_t j1 = 0;
      for (size_t j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = cost[i0 - 1][j - 1] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (size_t j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> column(n, -1);
  for (size_t j = 1; j <= m; ++j)
    if (p[j] != 0) column[p[j] - 1] = static_cast<int>(j - 1);
  return column;
}

}  // namespace

std::vector<int> MatchNearest(const std::vector<std::complex<double>>& golden,
                              const std::vector<std::complex<double>>& computed) {
  std::vector<int> match(golden.size(), -1);
  if (golden.empty() || computed.empty()) return match;
  const bool by_golden = golden.size() <= computed.size();
  const auto& rows = by_golden ? golden : computed;
  const auto& columns = by_golden ? computed : golden;
  std::vector<std::vector<double>> cost(rows.size(), std::vector<double>(columns.size()));
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < columns.size(); ++j) cost[i][j] = std::abs(rows[i] - columns[j]);
  const std::vector<int> column = MinimumCostAssignment(cost, columns.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    if (by_golden) {
      match[i] = column[i];
    } else if (column[i] >= 0) {
      match[static_cast<size_t>(column[i])] = static_cast<int>(i);
    }
  }
  return match;
}

std::string GoldenComparison::Table() const {
  std::ostringstream os;
  std::string set;
  for (const std::string& o : overrides) set += " --set " + o;
  os << file << (fixed ? " (fixed: the report's printed vector)" : " <- " + problem + set) << "\n";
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
    std::vector<std::vector<double>> golden_eig;
    try {
      c.fixed = g.value("fixed", false);
      if (g.contains("overrides")) c.overrides = g.at("overrides").get<std::vector<std::string>>();
      g.at("gains_report_units").get<std::vector<double>>();
      g.at("gain_tolerance_rel").get<double>();
      if (!c.fixed) {
        g.at("eigenvalue_tolerance_abs").get<double>();
        golden_eig = g.at("closed_loop_eigenvalues").get<std::vector<std::vector<double>>>();
      }
    } catch (const nlohmann::json::exception& e) {
      ThrowProblemError(file, 0, "", std::string("a field of the golden file is malformed: ") +
                                         Printable(e.what(), 160));
    }
    if (golden_eig.size() > 1000) {  // the assignment is cubic in the count
      ThrowProblemError(file, 0, "closed_loop_eigenvalues", "more than 1000 eigenvalues");
    }
    for (size_t k = 0; k < golden_eig.size(); ++k) {
      if (golden_eig[k].size() != 2) {
        ThrowProblemError(file, 0, "closed_loop_eigenvalues",
                          "entry " + std::to_string(k + 1) + " is not one [re, im] pair");
      }
    }
    const Problem problem = LoadProblem((fs::path(source_dir) / c.problem).string(), c.overrides);
    const nlohmann::json summary = RunProblem(problem).summary;
    if (!summary.contains("gains")) {
      throw std::runtime_error(c.problem + ": the design produced no gains (" +
                               summary.value("termination", std::string("?")) + ")");
    }
    c.updated = g;
    // A list of another length is a change: one "count" row that fails
    // (tolerance 0), then the components both lists have.
    const auto count_row = [&c](const std::string& what, size_t golden_n, size_t computed_n) {
      if (golden_n == computed_n) return;
      c.labels.push_back(what + ".count");
      c.golden.push_back(static_cast<double>(golden_n));
      c.computed.push_back(static_cast<double>(computed_n));
      c.tolerance_abs.push_back(0.0);
    };
    const std::vector<double> gains = summary.at("gains").at("report_units").get<std::vector<double>>();
    const std::vector<double> golden_gains = g.at("gains_report_units").get<std::vector<double>>();
    const double rel = g.at("gain_tolerance_rel").get<double>();
    count_row("gains", golden_gains.size(), gains.size());
    for (size_t i = 0; i < golden_gains.size() && i < gains.size(); ++i) {
      std::string label = "g";  // not "g" + to_string: GCC 12's -Wrestrict false positive
      label += std::to_string(i + 1);
      c.labels.push_back(label);
      c.golden.push_back(golden_gains[i]);
      c.computed.push_back(gains[i]);
      c.tolerance_abs.push_back(rel * std::abs(golden_gains[i]));
    }
    if (!c.fixed) {
      c.updated["gains_report_units"] = gains;
      const nlohmann::json eig = summary.at("closed_loop").at("eigenvalues");
      c.updated["closed_loop_eigenvalues"] = eig;
      const double etol = g.at("eigenvalue_tolerance_abs").get<double>();
      std::vector<std::complex<double>> want, got;
      for (const auto& l : golden_eig) want.emplace_back(l[0], l[1]);
      for (const auto& l : eig) got.emplace_back(l.at(0).get<double>(), l.at(1).get<double>());
      count_row("eigenvalues", want.size(), got.size());
      const std::vector<int> match = MatchNearest(want, got);
      for (size_t k = 0; k < want.size(); ++k) {
        if (match[k] < 0) continue;  // the computed list is shorter: the count row fails
        const std::complex<double> l = got[static_cast<size_t>(match[k])];
        for (int part = 0; part < 2; ++part) {
          c.labels.push_back("lambda" + std::to_string(k + 1) + (part ? ".im" : ".re"));
          c.golden.push_back(part ? want[k].imag() : want[k].real());
          c.computed.push_back(part ? l.imag() : l.real());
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
