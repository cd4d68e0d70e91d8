#pragma once
// Runs the `rescueplan` binary as a subprocess in a fresh, empty folder per test, capturing exit code,
// stdout and stderr.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace rescueplan::app_testing {

namespace fs = std::filesystem;

inline fs::path test_data(const std::string& relative) { return fs::path(RESCUEPLAN_TEST_DATA_DIR) / relative; }
inline fs::path scenario_fixture(const std::string& name) { return test_data("scenarios/" + name + ".json"); }

inline std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string quoted(const std::string& arg) {
  std::string q(1, '\'');
  for (char c : arg) {
    if (c == '\'')
      q.append("'\\''");
    else
      q.push_back(c);
  }
  q.push_back('\'');
  return q;
}

struct Result {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// A fresh, empty folder per test (the command's output goes there), removed afterwards.
class Command : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "-" + info->name();
    for (char& c : name)
      if (c == '/') c = '-';
    dir = fs::temp_directory_path() / ("rescueplan-app-" + name + "-" + std::to_string(static_cast<long>(::getpid())));
    fs::remove_all(dir);
    fs::create_directories(dir);
    captured = fs::temp_directory_path() / ("rescueplan-app-capture-" + std::to_string(static_cast<long>(::getpid())));
    fs::create_directories(captured);
  }
  void TearDown() override {
    fs::remove_all(dir);
    fs::remove_all(captured);
  }

  Result rescueplan(const std::vector<std::string>& args) const { return run(RESCUEPLAN_BINARY, args); }

  // The same for another copy of the binary.
  Result run(const std::string& binary, const std::vector<std::string>& args) const {
    std::string command = quoted(binary);
    for (const std::string& a : args) command.append(" ").append(quoted(a));
    command.append(" >").append(quoted((captured / "stdout").string()));
    command.append(" 2>").append(quoted((captured / "stderr").string()));
    const int status = std::system(command.c_str());
    Result run;
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.out = slurp(captured / "stdout");
    run.err = slurp(captured / "stderr");
    return run;
  }

  std::vector<std::string> files_in_dir() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    return names;
  }

  fs::path dir;
  fs::path captured;
};


}  // namespace rescueplan::app_testing
