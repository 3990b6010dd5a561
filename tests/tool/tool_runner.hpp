// Test helpers: run the built wbgrasp binary (WBGRASP_TOOL) in a scratch directory.
#pragma once

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace wbgrasp::test {

namespace fs = std::filesystem;

struct Run {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// A fresh empty directory under the system temp directory, removed at the end of the scope.
struct TempDir {
  fs::path path;
  TempDir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("wbgrasp_tool_test_" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

/// Runs `wbgrasp args...` with stdout and stderr captured in files of `scratch`. With a time limit
/// (seconds > 0) it runs under timeout(1), killed 5 s after the limit: code 124 says it timed out,
/// 128 + n that signal n ended it; without one a signal gives code -1.
inline Run run(const fs::path& scratch, const std::vector<std::string>& args, int time_limit_seconds = 0) {
  std::string cmd =
      time_limit_seconds > 0 ? "timeout --kill-after=5 " + std::to_string(time_limit_seconds) + " " : std::string();
  cmd += quoted(WBGRASP_TOOL);
  // appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on " " + std::string&&
  for (const std::string& a : args) {
    cmd += ' ';
    cmd += quoted(a);
  }
  const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  cmd += " >";
  cmd += quoted(out.string());
  cmd += " 2>";
  cmd += quoted(err.string());
  const int status = std::system(cmd.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

inline std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace wbgrasp::test
