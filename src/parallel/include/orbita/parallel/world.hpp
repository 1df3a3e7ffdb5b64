#pragma once
// The ranks this process runs with: the MPI world when it was started by mpirun (or srun) and
// Orbita was built with MPI, else one rank. MPI is initialised on the first call and finalised
// when the last reference goes. Kept apart from the simulator libraries, which see only
// orbita::par::Comm (core/comm.hpp) and build without MPI.
#include <memory>

#include "orbita/core/comm.hpp"

namespace orbita::par {

// True when the environment names an MPI launcher's rank (OMPI_COMM_WORLD_SIZE, PMI_SIZE, ...).
bool launched_by_mpi();
// Call once per process. Throws InputError when launched by MPI with several ranks but built
// without MPI.
std::shared_ptr<const Comm> world_comm();
// Whether this build can run on several ranks.
bool built_with_mpi();

}  // namespace orbita::par
