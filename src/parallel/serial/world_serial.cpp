// world_comm() of a build without MPI: one rank, and a clear refusal under mpirun with more.
#include <cstdlib>
#include <string>

#include "orbita/core/errors.hpp"
#include "orbita/parallel/world.hpp"

namespace orbita::par {

bool built_with_mpi() {
  return false;
}

std::shared_ptr<const Comm> world_comm() {
  const char* n = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (n && std::string(n) != "1")
    throw InputError(
        "this orbita was built without MPI (no libopenmpi-dev found by CMake): "
        "it cannot run on " +
        std::string(n) + " ranks; install libopenmpi-dev and rebuild");
  return serial_comm();
}

}  // namespace orbita::par
