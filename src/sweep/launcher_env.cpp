// What an MPI launcher leaves in the environment of the processes it starts.
#include <cstdlib>
#include <string>

#include <fmt/format.h>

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

std::string mpi_launch_refusal(const std::string& command) {
  if (built_with_mpi() || launcher_world_size() <= 1) return "";
  return fmt::format("this grainpulse was built without MPI (GRAINPULSE_MPI=OFF), so under an MPI launcher each of the {} "
                     "processes would run the whole {}; rebuild with OpenMPI installed (libopenmpi-dev), or run without "
                     "mpirun (--jobs J)",
                     launcher_world_size(), command);
}

}  // namespace gp::sweep
