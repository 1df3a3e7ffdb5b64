#pragma once
// Whole-file seals for the files Orbita writes once (snapshots, checkpoint files, maps).
//
// HDF5 checksums its metadata headers but not everything it parses (fractal-heap blocks of link
// and attribute names are unchecked by default), and libhdf5 1.10 can crash on a file with a few
// flipped bytes there. So a sealed file starts with a 512-byte HDF5 user block, which the library
// skips, holding a checksum of everything after it; the reader checks it before libhdf5 sees a
// byte, and a damaged or cut file is refused with a FileError instead. h5py, yt and h5dump read
// sealed files as any other HDF5 file. Files without a seal (written by other codes, or the
// time series, which grows in place) are opened as before.
#include <cstdint>
#include <filesystem>

namespace orbita::io::h5 {

// Size of the user block a sealed file is created with (File::create(path, kSealed)).
inline constexpr std::uint64_t kSealBytes = 512;

// Writes the seal into the user block of a closed file that was created with one.
void seal(const std::filesystem::path& path);

// Whether `path` starts with a seal's user block (its contents not checked).
bool has_seal_block(const std::filesystem::path& path);

// Throws FileError if `path` carries a seal that does not match its contents (or its size).
// Files without a seal pass unchecked.
void verify_seal(const std::filesystem::path& path);

// 64-bit FNV-1a over 8-byte little-endian words (then the tail bytes): the seal's checksum.
std::uint64_t seal_checksum(const unsigned char* data, std::size_t n, std::uint64_t h);

}  // namespace orbita::io::h5
