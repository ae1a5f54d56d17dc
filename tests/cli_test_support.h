#ifndef ANTENNA_TESTS_CLI_TEST_SUPPORT_H_
#define ANTENNA_TESTS_CLI_TEST_SUPPORT_H_

// A test of the real CLI as a user meets it: a fresh folder per test, the
// antenna binary run through the shell with its stdout and stderr caught,
// and the checks every bad-input row makes (exit 2, one stderr line,
// nothing written).

#include <sys/wait.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "test_folder.h"

namespace antenna::testing {

class CliTest : public ::testing::Test {
 protected:
  /// `prefix` names the test's folder (FreshTestFolder: unique to the process).
  explicit CliTest(std::string prefix) : prefix_(std::move(prefix)) {}

  void SetUp() override {
    dir_ = FreshTestFolder(prefix_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// Writes `text` as the test folder's file `name`; returns its path.
  std::string Problem(const std::string& text, const std::string& name = "p.yaml") {
    const std::filesystem::path file = dir_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
  }
  /// Runs the CLI with `args` (already quoted where needed), in `cwd` if
  /// given, with `env` before it (e.g. "env PATH=..."); returns its exit code.
  int Antenna(const std::string& args, const std::string& env = "", const std::string& cwd = "") {
    const std::string cmd = (cwd.empty() ? "" : "cd '" + cwd + "' && ") + env + " " + std::string(ANTENNA_CLI) + " " +
                            args + " > " + (dir_ / "stdout").string() + " 2> " + (dir_ / "stderr").string() +
                            " < /dev/null";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  }
  static std::string Read(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  static int Lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }
  std::string Err() { return Read(dir_ / "stderr"); }
  std::string Out() { return Read(dir_ / "stdout"); }
  nlohmann::json Summary(const std::filesystem::path& out) { return nlohmann::json::parse(Read(out / "summary.json")); }
  /// Bad input: exit 2, one stderr line containing `what` (no ":0:"),
  /// nothing at the output folder, nothing on stdout.
  void ExpectBadInput(const std::string& args, const std::string& what, const std::string& env = "") {
    const std::filesystem::path out = dir_ / "out";
    EXPECT_EQ(Antenna(args + " --out " + out.string(), env), 2) << args << "\n" << Err();
    const std::string err = Err();
    EXPECT_NE(err.find(what), std::string::npos) << err;
    EXPECT_EQ(Lines(err), 1) << err;
    EXPECT_EQ(err.find(":0:"), std::string::npos) << err;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
    EXPECT_EQ(Out(), "");
  }

  std::filesystem::path dir_;

 private:
  std::string prefix_;
};

}  // namespace antenna::testing

#endif  // ANTENNA_TESTS_CLI_TEST_SUPPORT_H_
