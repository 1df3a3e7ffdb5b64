#pragma once
// Room on disk before an in-place write: the file is extended (posix_fallocate) to its HDF5
// end of allocation plus `bytes` before HDF5 writes anything, so a full disk or a file-size
// limit fails here, with the file still as its last flush left it, instead of half-way through
// HDF5's writes (which leaves a file that no longer opens).
#include <cstdint>

#include "h5/h5.hpp"

namespace orbita::io {

// Throws FileError naming the file when the room cannot be had.
void reserve_space(const h5::File& f, std::uint64_t bytes);

}  // namespace orbita::io
