#ifndef ANTENNA_JOBS_GOLDEN_H_
#define ANTENNA_JOBS_GOLDEN_H_

// Regression guard for gain vectors: tests/golden/*.json hold the gains (and
// closed-loop eigenvalues) of every design problem with a tolerance per
// component and its reason. CheckGolden recomputes and compares; UpdateGolden
// rewrites the computed values deliberately (antenna golden --update).

#include <complex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace antenna {

// A golden file is a JSON object with the keys `problem` (the problem
// file, relative to the source tree), `overrides` (optional: --set
// overrides the problem runs with, e.g. ["design.method=min_norm"]),
// `fixed` (optional: a vector that never changes, not rewritten by
// --update), `gains_report_units`, `gain_tolerance_rel` and, unless fixed,
// `closed_loop_eigenvalues` ([re, im] pairs) and `eigenvalue_tolerance_abs`,
// and `why` (the reason for the tolerances). Any other key is bad input.
//
// The gains are compared component by component; the eigenvalues are
// matched golden to computed by a unique nearest assignment (the least sum
// of distances |golden - computed|, MatchNearest), not by position: the
// computed list is sorted by imaginary part, and eigenvalues a few 1e-4
// apart swap places with rounding. A list whose length differs from the
// golden one is a change (a "count" row), not an error.
struct GoldenComparison {
  std::string file;          ///< the golden file
  std::string problem;       ///< the problem file it guards
  std::vector<std::string> overrides;  ///< the golden file's --set overrides
  bool fixed = false;        ///< a fixed entry (the report's printed vector)
  std::vector<std::string> labels;
  std::vector<double> golden, computed, tolerance_abs;
  std::vector<bool> within;
  bool passed = true;
  nlohmann::json updated;    ///< the golden file as it would be rewritten

  /// golden | computed | difference | tolerance, one line per component.
  std::string Table() const;
};

/// The unique assignment of `golden` to `computed` with the least sum of
/// distances |golden[i] - computed[j]| (the Hungarian method; the lists are
/// short). Returns, for each golden entry, the index of its computed one,
/// or -1 when `computed` is shorter and the entry has none.
std::vector<int> MatchNearest(const std::vector<std::complex<double>>& golden,
                              const std::vector<std::complex<double>>& computed);

/// Compares every *.json of `golden_dir` with a fresh run of its problem
/// (paths in the files are relative to `source_dir`).
std::vector<GoldenComparison> CheckGolden(const std::string& golden_dir,
                                          const std::string& source_dir);

}  // namespace antenna

#endif  // ANTENNA_JOBS_GOLDEN_H_
