#pragma once
// Whole-file seals of the files Orbita writes once (snapshots, checkpoint files, maps; see
// src/io/h5/seal.hpp): a file whose bytes changed after writing is refused before libhdf5 reads
// it. A file edited on purpose (h5py, h5repack) is accepted again once re-sealed.
#include <filesystem>

namespace orbita::io {

// Seals `path` as it is now. Throws FileError if it is not a sealed Orbita file (one written with
// the seal's user block) or cannot be written.
void reseal(const std::filesystem::path& path);

}  // namespace orbita::io
