#pragma once
// Runs the orbita executable as a user would, capturing its exit code and output.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "orbita/test_support/scratch.hpp"

namespace orbita_test {

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr together
};

// `args` is appended to the orbita path; DISPLAY is unset so nothing can reach an X server.
inline Result run_orbita(const std::string& args) {
  const std::string cmd =
      "env -u DISPLAY OMP_NUM_THREADS=2 " + std::string(ORBITA_EXE) + " " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// An empty directory under this test process's scratch root (removed when the process exits).
inline std::filesystem::path scratch(const std::string& name) {
  return scratch_dir(name);
}

inline std::filesystem::path write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}

inline std::string scene(const std::string& name) {
  return std::string(ORBITA_SOURCE_DIR) + "/scenes/" + name;
}

}  // namespace orbita_test
