// The labelled parts as STEP, BREP and IGES files in a temporary folder,
// made once per test binary by demold-datasets.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace demold::fuzz {

inline const std::filesystem::path& test_parts() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() /
                   ("demold_fuzz_parts_" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    const std::string cmd = std::string(DEMOLD_DATASETS_EXE) + " " +
                            d.string() +
                            " --formats step,brep,iges 2>/dev/null";
    if (std::system(cmd.c_str()) != 0) ADD_FAILURE() << cmd;
    return d;
  }();
  return dir;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::filesystem::path write_mutant(const std::string& name,
                                          const std::string& text) {
  const auto p = test_parts() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

}  // namespace demold::fuzz
