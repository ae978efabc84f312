// SPDX-License-Identifier: MIT
// Cost of reading and checking model files: a study applies design factors to its base model thousands of
// times, so reading must stay far below a run's cost. Prints a table; asserts nothing.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "seacable/io/load_model.hpp"

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "tests/data/good";
  std::printf("%-28s %10s %14s\n", "file", "reads", "us per read");
  for (const char* name : {"minimal_lift.toml", "every_key.toml"}) {
    std::ifstream in(dir + "/" + name);
    if (!in) {
      std::fprintf(stderr, "cannot open %s/%s (run from the source root or pass the folder)\n", dir.c_str(),
                   name);
      return 2;
    }
    std::stringstream text;
    text << in.rdbuf();
    const int reads = 2000;
    std::size_t lines = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < reads; ++i)
      lines += seacable::io::parse_model(text.str(), name).lines.size();
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-28s %10d %14.1f\n", name, reads, us / reads);
    if (lines == 0) return 1;  // keeps the work observable
  }
  return 0;
}
