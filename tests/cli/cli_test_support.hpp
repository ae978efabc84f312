// SPDX-License-Identifier: MIT
// Running the seacable executable from tests as a user would: exit status, stdout, stderr, scratch space.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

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

}  // namespace cli_test
