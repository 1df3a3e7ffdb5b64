#pragma once
// One scratch directory per test process, removed when the process exits normally:
//   temp_directory_path() / "orbita_test_<executable>_<pid>" / <name> / ...
// Tests that write files take their place from scratch_dir(name) (or under scratch_root()), so a
// run leaves nothing behind in /tmp. Set ORBITA_KEEP_SCRATCH (to anything) to keep the files for a
// look after the run; a crashed or killed process keeps them too (they are named by its pid).
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace orbita_test {

namespace detail {

// Apart from the root object, so that asking to keep a root never makes one.
inline bool keep_root = false;

class ScratchRoot {
 public:
  ScratchRoot() : pid_(::getpid()) {
    std::error_code ec;
    std::string tag = std::filesystem::read_symlink("/proc/self/exe", ec).filename().string();
    if (ec || tag.empty()) tag = "process";
    path_ = std::filesystem::temp_directory_path() /
            ("orbita_test_" + tag + "_" + std::to_string(pid_));
    std::filesystem::create_directories(path_);
  }
  // Runs after main returns, so after every test. A forked child that ends through exit() runs it
  // too: only the process that made the directory removes it, never one whose parent still uses it.
  ~ScratchRoot() {
    if (::getpid() != pid_ || keep_root || std::getenv("ORBITA_KEEP_SCRATCH")) return;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchRoot(const ScratchRoot&) = delete;
  ScratchRoot& operator=(const ScratchRoot&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  pid_t pid_;
  std::filesystem::path path_;
};

// Made at first use (a process that writes nothing makes no directory), destroyed at exit.
inline ScratchRoot& scratch_root_object() {
  static ScratchRoot root;
  return root;
}

}  // namespace detail

// This process's scratch directory, created on first use.
inline const std::filesystem::path& scratch_root() {
  return detail::scratch_root_object().path();
}

// scratch_root() / name, emptied: each call starts from nothing, as a fresh directory would.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path d = scratch_root() / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// Keeps the scratch root, if one was made, at exit (fuzz_cli: failing cases stay for a rerun).
inline void keep_scratch() {
  detail::keep_root = true;
}

}  // namespace orbita_test
