#ifndef ANTENNA_JOBS_GOLDEN_H_
#define ANTENNA_JOBS_GOLDEN_H_

// Regression guard for gain vectors: tests/golden/*.json hold the gains (and
// closed-loop eigenvalues) of every design problem with a tolerance per
// component and its reason. CheckGolden recomputes and compares; UpdateGolden
// rewrites the computed values deliberately (antenna golden --update).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace antenna {

struct GoldenComparison {
  std::string file;          ///< the golden file
  std::string problem;       ///< the problem file it guards ("" for fixed entries)
  bool fixed = false;        ///< a fixed entry (the report's printed vector)
  /// The result depends on the build's rounding (a solver stopped at its
  /// cap): compared in optimized (NDEBUG) builds only.
  bool optimized_build_only = false;
  std::vector<std::string> labels;
  std::vector<double> golden, computed, tolerance_abs;
  std::vector<bool> within;
  bool passed = true;
  nlohmann::json updated;    ///< the golden file as it would be rewritten

  /// golden | computed | difference | tolerance, one line per component.
  std::string Table() const;
};

/// Compares every *.json of `golden_dir` with a fresh run of its problem
/// (paths in the files are relative to `source_dir`).
std::vector<GoldenComparison> CheckGolden(const std::string& golden_dir,
                                          const std::string& source_dir);

}  // namespace antenna

#endif  // ANTENNA_JOBS_GOLDEN_H_
