#ifndef ANTENNA_TESTS_TEST_FOLDER_H_
#define ANTENNA_TESTS_TEST_FOLDER_H_

// A test's scratch folder, unique to the running process: two checkouts
// (or two ctest runs) on one machine never share, and so never delete, each
// other's folders. ctest runs every gtest in a process of its own, so the
// pid alone separates concurrent tests; the test's name makes a leftover
// recognisable.

#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace antenna::testing {

/// <tmp>/antenna-<pid>-<prefix><current test's name>, created empty.
inline std::filesystem::path FreshTestFolder(const std::string& prefix) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : std::string("none");
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("antenna-" + std::to_string(::getpid()) + "-" + prefix + test);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace antenna::testing

#endif  // ANTENNA_TESTS_TEST_FOLDER_H_
