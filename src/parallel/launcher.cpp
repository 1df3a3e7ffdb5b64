// Whether an MPI launcher started this process: its rank-count variables are set.
#include <cstdlib>

#include "orbita/parallel/world.hpp"

namespace orbita::par {

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace orbita::par
