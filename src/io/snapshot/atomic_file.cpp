#include "orbita/io/atomic_file.hpp"

#include <unistd.h>

#include "orbita/core/errors.hpp"

namespace orbita::io {

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  temp_ = target_;
  temp_ += ".tmp." + std::to_string(::getpid());
  std::error_code ec;
  if (target_.has_parent_path()) std::filesystem::create_directories(target_.parent_path(), ec);
  if (ec)
    throw FileError("cannot create directory " + target_.parent_path().string() + ": " +
                    ec.message());
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void AtomicFile::commit() {
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec)
    throw FileError("cannot rename " + temp_.string() + " to " + target_.string() + ": " +
                    ec.message());
  committed_ = true;
}

}  // namespace orbita::io
