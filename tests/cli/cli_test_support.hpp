// SPDX-License-Identifier: MIT
// Running the seacable executable from tests as a user would: exit status, stdout, stderr, scratch space.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace cli_test {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;
  std::string out, err;
};

/// A fresh empty directory, removed with its contents when the test ends.
struct ScratchDirectory {
  fs::path path;
  ScratchDirectory() {
    path = fs::temp_directory_path() / ("seacable-cli-" + std::to_string(std::random_device{}()));
    fs::create_directories(path);
  }
  ~ScratchDirectory() { fs::remove_all(path); }
  [[nodiscard]] std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(path), fs::directory_iterator()));
  }
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs seacable with `args` (shell words), capturing its exit status, stdout and stderr.
inline Outcome run(const std::string& args, const ScratchDirectory& scratch) {
  const auto out = scratch.path / "stdout.txt", err = scratch.path / "stderr.txt";
  const std::string command = std::string("'") + SEACABLE_EXECUTABLE + "' " + args + " > '" + out.string() +
                              "' 2> '" + err.string() + "'";
  const int raw = std::system(command.c_str());
  Outcome o{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
  fs::remove(out);
  fs::remove(err);
  return o;
}

inline std::string data(const std::string& name) {
  return "'" + std::string(SEACABLE_TEST_DATA) + "/" + name + "'";
}

/// Starts seacable with `args` in the background; its output goes to `log`.
inline pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> words{SEACABLE_EXECUTABLE};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words)
    argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  pid_t pid = -1;
  REQUIRE(posix_spawn(&pid, SEACABLE_EXECUTABLE, &actions, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

/// Its exit status, or minus the signal that ended it.
inline int wait_status(pid_t pid) {
  int raw = 0;
  waitpid(pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -WTERMSIG(raw);
}

}  // namespace cli_test
