#pragma once
// Initial conditions from GADGET (format 3, HDF5), SWIFT and Orbita snapshots: every particle type
// of one file, or of every part `name.0.hdf5` ... `name.(N-1).hdf5` of a multi-file snapshot.
//
// Layout read (GADGET-2/4 user guides, "Format 3"; SWIFT's snapshot documentation):
//   /Header attributes NumPart_ThisFile, NumPart_Total, NumPart_Total_HighWord (6 each),
//     MassTable (6: the mass of a type whose Masses dataset is absent), Time, BoxSize (scalar or
//     3), NumFilesPerSnapshot; Omega0, Redshift, Flag_Entropy_ICs when present.
//   /PartTypeN datasets Coordinates (N x 3), Velocities (N x 3), ParticleIDs (u32 or u64), Masses;
//     gas: InternalEnergy | InternalEnergies, SmoothingLength | SmoothingLengths, Density |
//     Densities; Softenings; point masses (Orbita): Radius, Names. Float or double.
// Values are returned in the file's own units (`units`); the caller converts them.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "orbita/core/domain.hpp"
#include "orbita/core/units.hpp"

namespace orbita::io {

enum class IcFormat { gadget, swift, orbita };
const char* format_name(IcFormat f);  // "GADGET", "SWIFT", "Orbita"

// Unit factors a scene gives; each one present replaces the file's.
struct GadgetUnitsOverride {
  std::optional<double> length_cgs, mass_cgs, velocity_cgs;
};

// The file's units: length, mass and velocity in cgs (time = length / velocity), and where
// they came from ("scene", "/Units (SWIFT)", "/Header", "/Parameters", "GADGET defaults").
struct FileUnits {
  double length_cgs = 0, mass_cgs = 0, velocity_cgs = 0;
  std::string source;
};

// GADGET's default units: kpc, 1e10 Msun and km/s (GADGET-2's parameter file defaults).
inline constexpr double kGadgetLengthCgs = 3.085678e21;
inline constexpr double kGadgetMassCgs = 1.989e43;
inline constexpr double kGadgetVelocityCgs = 1e5;

// One particle type, gathered over every file part; optional fields are empty when absent.
struct GadgetParticles {
  std::size_t count = 0;
  std::vector<std::uint64_t> ids;
  std::vector<double> pos, vel;  // count x 3, row-major
  std::vector<double> mass;      // from Masses, else MassTable
  std::vector<double> u, h, rho, softening, radius;
  std::vector<std::string> names;  // Orbita's point masses
  std::string h_dataset;           // "SmoothingLength" or "SmoothingLengths" when h is read
};

struct GadgetFile {
  std::filesystem::path path;                // as given
  std::vector<std::filesystem::path> parts;  // the files read (one unless multi-file)
  IcFormat format = IcFormat::gadget;
  double time = 0;               // /Header Time, file units
  double box_size = 0;           // /Header BoxSize (first entry when a vector)
  std::optional<Domain> domain;  // Orbita's /Header BoxLo, BoxHi, Periodic, Dimension
  FileUnits units;
  std::optional<UnitSystem> orbita_units;  // Orbita's /Units, exactly as written
  // Orbita: the original run's resolved scene, /Parameters (dotted key -> TOML value text).
  std::map<std::string, std::string> parameters;
  bool has_checkpoint = false;           // Orbita: the file has /Checkpoint
  std::array<GadgetParticles, 6> types;  // /PartType0 ... /PartType5
  std::vector<std::string> messages;     // assumptions made (default units, ...)
};

// Reads `path`. Throws FileError naming the file and the group, dataset or attribute for a
// missing file, a missing or malformed dataset, a row count that disagrees with NumPart_ThisFile,
// a multi-file snapshot with a missing part, a cosmological file (Omega0 > 0 with a scale factor
// Time in (0, 1), Redshift > 0, or SWIFT's "Cosmological run"), or entropy initial conditions.
GadgetFile read_gadget_ics(const std::filesystem::path& path, const GadgetUnitsOverride& units);

}  // namespace orbita::io
