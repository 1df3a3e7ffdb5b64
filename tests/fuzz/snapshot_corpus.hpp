#pragma once
// The damaged-snapshot corpus: byte-level damage (truncation, flipped bytes) and structural
// damage through the HDF5 API, each applied to a copy of a good snapshot.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "rng.hpp"

namespace orbita_fuzz {

struct Damage {
  std::string what;
  std::function<void(const std::filesystem::path&)> apply;  // edits the copy in place
};

// `truncations` cut points (0, inside the superblock, then spread over the file) and `flips`
// damaged bytes (half in the first 4 KiB, where the superblock and the root metadata live).
std::vector<Damage> byte_damages(std::uintmax_t size, int truncations, int flips, Rng& rng);

// Deleted groups, datasets and attributes; datasets of the wrong shape or type; zero particles;
// NaN, negative and zero values; wrong attribute types; bad links; checkpoint damage. At most
// `limit` of them, a deterministic choice spread over every kind.
std::vector<Damage> structural_damages(const std::filesystem::path& good, std::size_t limit,
                                       Rng& rng);

}  // namespace orbita_fuzz
