#ifndef ANTENNA_TESTS_SUMMARY_VALUES_H_
#define ANTENNA_TESTS_SUMMARY_VALUES_H_

// A job's summary against the committed one (results/.../summary.json):
// the smoke tests of the committed problems check the values, not that a
// file exists.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace antenna::testing {

/// Every value of `committed` is in `computed`: strings and booleans equal,
/// numbers within `rel` relative (1e-9 absolute near 0), arrays of the same
/// length; not the run's times, the tool, the file's path, the job's id,
/// nor the keys in `skipped` (the solver's counts and per-start results
/// change with the build: the golden tests hold the gains). Returns the
/// number of values compared.
inline int ExpectSameValues(const nlohmann::json& committed, const nlohmann::json& computed, const std::string& where,
                            const std::set<std::string>& skipped, double rel = 1e-6) {
  static const std::set<std::string> kRunOnly = {"wall_time_s",        "design_wall_time_s", "job_wall_time_s",
                                                 "simulation_wall_time_s", "tool",           "execution",
                                                 "file",               "job_id"};
  if (committed.is_object()) {
    if (!computed.is_object()) {
      ADD_FAILURE() << where << ": not an object";
      return 0;
    }
    int n = 0;
    for (const auto& [key, value] : committed.items()) {
      if (kRunOnly.count(key) || skipped.count(key)) continue;
      if (!computed.contains(key)) {
        ADD_FAILURE() << where << "/" << key << ": missing";
        continue;
      }
      n += ExpectSameValues(value, computed[key], where + "/" + key, skipped, rel);
    }
    return n;
  }
  if (committed.is_array()) {
    if (!computed.is_array() || computed.size() != committed.size()) {
      ADD_FAILURE() << where << ": " << computed.dump() << " is not an array of " << committed.size();
      return 0;
    }
    int n = 0;
    for (size_t i = 0; i < committed.size(); ++i) {
      n += ExpectSameValues(committed[i], computed[i], where + "/" + std::to_string(i), skipped, rel);
    }
    return n;
  }
  if (committed.is_number() && computed.is_number()) {
    const double a = committed.get<double>(), b = computed.get<double>();
    EXPECT_LE(std::abs(a - b), rel * std::abs(a) + 1e-9) << where << ": committed " << a << ", computed " << b;
  } else {
    EXPECT_EQ(computed, committed) << where;
  }
  return 1;
}

/// The committed summary.json at `path`.
inline nlohmann::json CommittedSummary(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace antenna::testing

#endif  // ANTENNA_TESTS_SUMMARY_VALUES_H_
