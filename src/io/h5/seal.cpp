// Whole-file seals in the HDF5 user block (see seal.hpp).
#include "h5/seal.hpp"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "orbita/core/errors.hpp"
#include "orbita/io/seal.hpp"

namespace orbita::io::h5 {

namespace {

constexpr char kMagic[] = "ORBITA-SEAL-1\n";
constexpr std::uint64_t kOffsetBasis = 14695981039346656037ull;
constexpr std::uint64_t kPrime = 1099511628211ull;

struct SealInfo {
  std::uint64_t size = 0;      // bytes of the whole file
  std::uint64_t checksum = 0;  // of bytes [kSealBytes, size)
};

// Checksum and size of everything after the user block.
SealInfo measure(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError("cannot read " + path.string());
  in.seekg(static_cast<std::streamoff>(kSealBytes));
  SealInfo s;
  s.checksum = kOffsetBasis;
  std::vector<unsigned char> buf(1 << 20);
  while (in) {
    in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    s.checksum = seal_checksum(buf.data(), got, s.checksum);
    s.size += got;
  }
  s.size += kSealBytes;
  return s;
}

}  // namespace

std::uint64_t seal_checksum(const unsigned char* data, std::size_t n, std::uint64_t h) {
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, data + i, 8);
    h = (h ^ w) * kPrime;
  }
  for (; i < n; ++i) h = (h ^ data[i]) * kPrime;
  return h;
}

void seal(const std::filesystem::path& path) {
  const SealInfo s = measure(path);
  std::string block = fmt::format("{}size {}\nfnv1a64w {:016x}\n", kMagic, s.size, s.checksum);
  block.resize(kSealBytes, '\0');
  std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
  if (!f) throw FileError("cannot seal " + path.string());
  f.write(block.data(), static_cast<std::streamsize>(block.size()));
  f.flush();
  if (!f) throw FileError("cannot seal " + path.string() + ": write failed");
}

bool has_seal_block(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[sizeof kMagic - 1] = {};
  in.read(head, sizeof head);
  return in.gcount() == static_cast<std::streamsize>(sizeof head) &&
         std::memcmp(head, kMagic, sizeof head) == 0;
}

void verify_seal(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;  // the opener names a missing or unreadable file
  char head[kSealBytes] = {};
  in.read(head, sizeof head);
  const auto got = static_cast<std::size_t>(in.gcount());
  const bool magic = got >= sizeof kMagic - 1 && std::memcmp(head, kMagic, sizeof kMagic - 1) == 0;
  // A seal whose first bytes were damaged still shows its checksum line.
  const bool remains = std::string_view(head, got).find("\nfnv1a64w ") != std::string_view::npos;
  if (!magic && remains)
    throw FileError(path.string() + ": damaged: its seal (first 512 bytes) was changed");
  if (!magic) return;  // not sealed
  unsigned long long size = 0, checksum = 0;
  const std::string text(head + sizeof kMagic - 1, sizeof head - (sizeof kMagic - 1));
  if (std::sscanf(text.c_str(), "size %llu\nfnv1a64w %llx", &size, &checksum) != 2)
    throw FileError(path.string() + ": damaged: its seal (first 512 bytes) cannot be read");
  const std::uint64_t actual = std::filesystem::file_size(path);
  if (actual != size)
    throw FileError(fmt::format("{}: damaged: {} bytes, written as {}{}", path.string(), actual,
                                size, actual < size ? " (cut short)" : ""));
  const SealInfo s = measure(path);
  if (s.checksum != checksum)
    throw FileError(fmt::format(
        "{}: damaged: contents changed after writing (checksum {:016x}, sealed as {:016x}); "
        "if it was edited on purpose, `orbita seal {}` accepts it as it is now",
        path.string(), s.checksum, static_cast<std::uint64_t>(checksum), path.string()));
}

}  // namespace orbita::io::h5

namespace orbita::io {

void reseal(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw FileError("no such file: " + path.string());
  if (!h5::has_seal_block(path))
    throw FileError(path.string() + ": not a sealed Orbita file (no seal in its first " +
                    std::to_string(h5::kSealBytes) + " bytes)");
  h5::seal(path);
}

}  // namespace orbita::io

namespace orbita::io::h5 {}  // namespace orbita::io::h5
