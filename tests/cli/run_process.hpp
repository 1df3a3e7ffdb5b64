#pragma once
// Runs the orbita executable as a user would, capturing its exit code and output.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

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

inline std::filesystem::path scratch(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() /
           ("orbita_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::filesystem::path write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}

inline std::string scene(const std::string& name) {
  return std::string(ORBITA_SOURCE_DIR) + "/scenes/" + name;
}

}  // namespace orbita_test
