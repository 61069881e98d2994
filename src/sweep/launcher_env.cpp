// What an MPI launcher leaves in the environment of the processes it starts.
#include <cstdlib>
#include <string>

#include "sweep/ranks.hpp"

namespace gp::sweep {

bool launched_by_mpi_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

int launcher_world_size() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_NTASKS"})
    if (const char* s = std::getenv(v)) {
      const int n = std::atoi(s);
      if (n > 0 && launched_by_mpi_launcher()) return n;
    }
  return 1;
}

}  // namespace gp::sweep
