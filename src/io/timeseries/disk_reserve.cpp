#include "timeseries/disk_reserve.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "orbita/core/errors.hpp"

namespace orbita::io {

void reserve_space(const h5::File& f, std::uint64_t bytes) {
  haddr_t eoa = 0;
  if (H5Fget_eoa(f.id(), &eoa) < 0) throw FileError("cannot query the size of " + f.name());
  const int fd = ::open(f.name().c_str(), O_WRONLY);
  if (fd < 0) throw FileError("cannot open " + f.name() + ": " + std::strerror(errno));
  const int err = ::posix_fallocate(fd, 0, static_cast<off_t>(eoa + bytes));
  ::close(fd);
  // File systems without preallocation: HDF5's own writes are then the only check.
  if (err == 0 || err == EOPNOTSUPP || err == EINVAL || err == ENOSYS) return;
  throw FileError("cannot write " + f.name() + ": no room for " + std::to_string(bytes) +
                  " more bytes (" + std::strerror(err) + ")");
}

}  // namespace orbita::io
