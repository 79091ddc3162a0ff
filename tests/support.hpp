#pragma once
// Shared test helpers: temporary directories, files, and paths of the source tree.
#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/io.hpp"

namespace plga::test {

inline std::filesystem::path source_dir() { return PLGA_SOURCE_DIR; }
/// A frozen ripe scenario (tests/data): loader and CLI tests name its lines, so it does not follow scenarios/.
inline std::filesystem::path ripe_yaml() { return source_dir() / "tests" / "data" / "ripe.yaml"; }

/// ripe_yaml() named `name`, with one demonstration per training context and one test state, quick to run;
/// `test`, when given, replaces its `test:` section (a YAML block ending in a newline).
inline std::string small_ripe_yaml(const std::string& name, const std::string& test = "") {
  std::ifstream in(ripe_yaml(), std::ios::binary);
  std::string text(std::istreambuf_iterator<char>(in), {});
  auto swap = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("tests/data/ripe.yaml has no '" + from + "'");
    text.replace(at, from.size(), to);
  };
  swap("name: ripe\n", "name: " + name + "\n");
  swap("counts: {demos_per_context: 10, test_states: 5}", "counts: {demos_per_context: 1, test_states: 1}");
  if (!test.empty()) {
    const auto from = text.find("\ntest:\n"), to = text.find("\ncounts:");
    if (from == std::string::npos || to == std::string::npos || to < from)
      throw std::runtime_error("tests/data/ripe.yaml has no test section before its counts");
    text.replace(from + 1, to - from, test);
  }
  return text;
}

/// plga::cpu_family(): the CPU family trained results depend on (core/io.hpp).
inline std::string cpu_family() { return plga::cpu_family(); }

/// The committed regression reference of an experiment for this CPU family, results/reference/<family>/
/// <experiment>.json (it may not exist: a family nobody has written one for has none).
inline std::filesystem::path reference_for(const std::string& experiment) {
  return source_dir() / "results" / "reference" / cpu_family() / (experiment + ".json");
}

/// A loopback port that was free a moment ago and has no listener now: connections to it are refused.
inline int closed_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  const bool bound = ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0 &&
                     ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0;
  ::close(fd);
  if (!bound) throw std::runtime_error("no free loopback port");
  return ntohs(addr.sin_port);
}

/// A fresh directory under the system temp dir, unique per process and call. The test process removes its
/// directories when it exits (a forked child leaves them to its parent); PLGA_KEEP_TEST_DIRS=1 keeps them to
/// look at after a failure.
inline std::filesystem::path temp_dir(const std::string& name) {
  struct Made {
    std::mutex lock;
    std::vector<std::pair<pid_t, std::filesystem::path>> dirs;
    ~Made() {
      const char* keep = std::getenv("PLGA_KEEP_TEST_DIRS");
      if (keep && std::string(keep) == "1") return;
      std::error_code ignored;
      for (const auto& [pid, dir] : dirs)
        if (pid == ::getpid()) std::filesystem::remove_all(dir, ignored);
    }
  };
  static Made made;
  static std::atomic<int> counter{0};
  auto dir = std::filesystem::temp_directory_path() /
             ("plga-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::lock_guard<std::mutex> hold(made.lock);
  made.dirs.emplace_back(::getpid(), dir);
  return dir;
}

inline std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// What running the plga-bench executable produced.
struct CliRun {
  int status = -1;     ///< exit status, -1 if it did not exit normally
  std::string output;  ///< stdout and stderr
};

/// Run `plga-bench ARGS` (the build's binary) with `env` assignments prefixed, e.g. "LP_NUM_THREADS=2".
inline CliRun run_cli(const std::string& args, const std::string& env = "") {
  const std::string command = env + " " + PLGA_CLI + " " + args + " 2>&1";
  CliRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof(buffer), pipe)) r.output.append(buffer, n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

/// run_cli from the working directory `dir`: relative arguments are as a user in `dir` types them.
inline CliRun run_cli_in(const std::filesystem::path& dir, const std::string& args, const std::string& env = "") {
  return run_cli(args, "cd '" + dir.string() + "' && " + env);
}

/// A refusal as the CLI gives it: exit status 2 and one line, "plga-bench: ...", never an internal error.
inline void require_one_line(const CliRun& r) {
  INFO(r.output);
  REQUIRE(r.status == 2);
  REQUIRE(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  REQUIRE_THAT(r.output, Catch::Matchers::StartsWith("plga-bench: "));
  REQUIRE_THAT(r.output, !Catch::Matchers::Contains("internal error"));
}

}  // namespace plga::test
