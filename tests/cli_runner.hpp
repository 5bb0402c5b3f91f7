// Runs the `shakebox` program as a user would, for the command-line tests of every
// folder: exit code, standard output and standard error.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "shakebox/io/json.hpp"

namespace shakebox::test {

struct CliResult {
  int code;         // exit code, -1 if killed by a signal
  std::string out;  // standard output
  std::string err;  // standard error
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `shakebox ARGS` (ARGS as a shell would split them).
inline CliResult run_cli(const std::string& args) {
  static int calls = 0;
  const auto stem = std::filesystem::temp_directory_path() /
                    ("shakebox_cli_" + std::to_string(::getpid()) + "_" + std::to_string(++calls));
  const auto out = stem.string() + ".out", err = stem.string() + ".err";
  const std::string cmd = std::string(SHAKEBOX_BINARY) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  CliResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

// `shakebox ARGS` in the background, sent SIGTERM once ready() holds (polled every 2 ms,
// for at most a minute): a run stopped at a moment of the test's choosing, to be resumed.
// The exit code, -1 when a signal ended it.
template <class Ready>
inline int run_cli_until(const std::string& args, Ready ready) {
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const std::string command = std::string("exec ") + SHAKEBOX_BINARY + " " + args + " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!ready() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// An empty directory of this test process under the temp directory.
inline std::filesystem::path scratch_dir(const std::string& prefix, const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(p);
  return p;
}

// j[key] as a number; a failed expectation (and an absurd value) when it is missing.
inline double json_number(const io::Json& j, const char* key) {
  const auto* v = j.find(key);
  EXPECT_NE(v, nullptr) << key;
  return v != nullptr && v->is_number() ? v->as_number() : -1e300;
}

// The newest snapshot of a run directory (names sort by step).
inline std::filesystem::path last_snapshot(const std::filesystem::path& run) {
  std::filesystem::path last;
  for (const auto& e : std::filesystem::directory_iterator(run / "snapshots")) {
    if (e.path().extension() == ".h5" && e.path() > last) last = e.path();
  }
  return last;
}

}  // namespace shakebox::test
