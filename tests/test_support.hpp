#pragma once
// Helpers for tests: where the repository and ../shared/reference are, and
// running the momav binary as a user would.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>

namespace momav::test {

inline std::string repo_dir() { return MOMAV_SOURCE_DIR; }
inline std::string geometry(const std::string& name) { return repo_dir() + "/geometries/" + name + ".yaml"; }

// ../shared/reference beside the repository, or "" when absent.
inline std::string shared_reference() {
  const char* env = std::getenv("MOMAV_SHARED_REFERENCE");
  if (env && std::filesystem::is_directory(env)) return env;
  const std::filesystem::path p = std::filesystem::path(repo_dir()) / ".." / "shared" / "reference";
  return std::filesystem::is_directory(p) ? p.lexically_normal().string() : std::string();
}
#define MOMAV_REQUIRE_SHARED(var)                                                        \
  const std::string var = ::momav::test::shared_reference();                              \
  if (var.empty()) GTEST_SKIP() << "../shared/reference is absent; test skipped";

struct RunResult {
  int status = -1;
  std::string out, err;
};

// Runs `momav ARGS` (a shell-quoted string) and captures stdout, stderr and the exit status.
inline RunResult run_momav(const std::string& args) {
  namespace fs = std::filesystem;
  static int counter = 0;
  const fs::path dir = fs::temp_directory_path() / ("momav_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string base = (dir / std::to_string(counter++)).string();
  const std::string cmd = std::string("'") + MOMAV_EXE + "' " + args + " >" + base + ".out 2>" + base + ".err";
  const int rc = std::system(cmd.c_str());
  RunResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  auto slurp = [](const std::string& p) {
    std::string s;
    if (FILE* f = std::fopen(p.c_str(), "rb")) {
      std::array<char, 4096> buf;
      std::size_t n;
      while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) s.append(buf.data(), n);
      std::fclose(f);
    }
    return s;
  };
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  fs::remove(base + ".out");
  fs::remove(base + ".err");
  return r;
}

// A fresh temporary directory for a test's files.
inline std::string temp_dir(const std::string& tag) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("momav_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

}  // namespace momav::test
