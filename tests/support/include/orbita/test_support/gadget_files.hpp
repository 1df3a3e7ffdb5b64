#pragma once
// GADGET/SWIFT initial-condition files for the tests, made by an independent writer
// (tests/io/write_gadget_ics.py, h5py through /usr/bin/python3), and the values it wrote.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace orbita::test {

// Whether /usr/bin/python3 can import h5py (the tests that need the writer skip otherwise).
inline bool have_h5py() {
  static const bool ok = std::system("/usr/bin/python3 -c 'import h5py' > /dev/null 2>&1") == 0;
  return ok;
}

// Writes the files of `modes` (comma-separated, see the script) into `dir`; false on failure.
inline bool write_gadget_ics(const std::string& modes, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const std::string cmd = "/usr/bin/python3 " ORBITA_SOURCE_DIR "/tests/io/write_gadget_ics.py " +
                          modes + " '" + dir.string() + "'";
  return std::system(cmd.c_str()) == 0;
}

// The .values listing: "PartTypeN/Name" -> the values, row-major (exact: strtod of Python's repr).
inline std::map<std::string, std::vector<double>> read_written_values(
    const std::filesystem::path& file) {
  std::map<std::string, std::vector<double>> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string key, v;
    s >> key;
    auto& vals = out[key];
    while (s >> v) vals.push_back(std::strtod(v.c_str(), nullptr));
  }
  return out;
}

}  // namespace orbita::test
