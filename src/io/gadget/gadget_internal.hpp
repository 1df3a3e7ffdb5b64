#pragma once
// The parts of the GADGET/SWIFT reader (read_gadget_ics.cpp puts them together).
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "h5/h5.hpp"
#include "orbita/io/gadget_ics.hpp"

namespace orbita::io::gadget {

// /Header of one file part, the counts with NumPart_Total_HighWord folded in.
struct Header {
  std::array<std::uint64_t, 6> this_file{}, total{};
  std::array<double, 6> mass_table{};
  double time = 0, box_size = 0;
  int files = 1;
};

Header read_header(const h5::Group& root);
// Refuses cosmological initial conditions and GADGET's entropy ICs (FileError naming the file and
// the attribute).
void check_not_cosmological(const h5::Group& root, const Header& h);
IcFormat detect_format(const h5::Group& root);
// The parts of a multi-file snapshot: `path` is name.K.hdf5 (any K); name.0 ... name.(n-1).
std::vector<std::filesystem::path> part_paths(const std::filesystem::path& path, int n);

// Units as the scene, /Units, /Header or /Parameters give them (see gadget_ics.hpp).
FileUnits read_units(const h5::Group& root, const GadgetUnitsOverride& scene,
                     std::vector<std::string>& messages);

// Appends the `rows` particles of /PartType<type> of one part to `out`.
void read_particles(const h5::Group& root, int type, std::uint64_t rows, double table_mass,
                    GadgetParticles& out);

}  // namespace orbita::io::gadget
