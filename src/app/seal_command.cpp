// `orbita seal FILE...`: a snapshot edited on purpose with another tool (h5py, h5repack) no longer
// matches the seal written with it and is refused as damaged; sealing it again accepts it.
#include <fmt/format.h>

#include "commands.hpp"
#include "orbita/io/seal.hpp"

namespace orbita::app {

int seal_command(const std::vector<std::filesystem::path>& files) {
  for (const auto& f : files) {
    io::reseal(f);
    fmt::print("{}: sealed\n", f.string());
  }
  return 0;
}

}  // namespace orbita::app
