#pragma once
// Runs the bench_all binary for end-to-end tests: exit code and combined output.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

extern char** environ;

namespace uavvlc::testing {

struct CliResult {
  int code = -1;
  std::string output;  // stdout and stderr
};

inline CliResult run_bench_all(const std::string& args) {
  const std::string cmd = std::string(UAVVLC_BENCH_ALL) + " " + args + " 2>&1";
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int st = pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// `/bin/sh -c "exec bench_all ARGS"` (ARGS may hold redirections; exec: the shell becomes
// bench_all, so the signal goes to bench_all itself), sent `sig` once ready() holds (or after
// 10 s). Returns the exit code, -signal if killed.
inline int run_bench_all_and_signal(const std::string& args, int sig, const std::function<bool()>& ready) {
  const std::string sh = "exec " + std::string(UAVVLC_BENCH_ALL) + " " + args;
  const char* argv[] = {"/bin/sh", "-c", sh.c_str(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0) return -1000;
  for (int i = 0; i < 2000 && !ready(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, sig);
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : WIFSIGNALED(st) ? -WTERMSIG(st) : -1000;
}

// The whole file as bytes ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// A fresh empty folder under the system temp dir, per test.
inline std::filesystem::path temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("uavvlc_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline void write_text(const std::filesystem::path& p, const std::string& s) { std::ofstream(p) << s; }

inline nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}

// Two runs of one sweep differ in their provenance (date, producer): compared without it.
inline nlohmann::json no_provenance(nlohmann::json doc) {
  if (doc.is_object()) doc.erase("provenance");
  return doc;
}

}  // namespace uavvlc::testing
