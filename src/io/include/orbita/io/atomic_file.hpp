#pragma once
// Write-then-rename: a file is written under a temporary name in the same directory and renamed
// into place by commit(), so readers (and a crash) never see a half-written file.
#include <filesystem>

namespace orbita::io {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the temporary file when commit() was not reached
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  void commit();  // rename temp -> target (atomic on POSIX within one file system)

 private:
  std::filesystem::path target_, temp_;
  bool committed_ = false;
};

}  // namespace orbita::io
