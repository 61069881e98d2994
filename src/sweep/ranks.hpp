// This process's place among the sweep's processes, and the MPI transport.
//
// Under `mpirun -n P` (or srun) rank 0 hands runs out dynamically to every
// rank, itself included, and gathers the rows; the other ranks only run what
// they are given. MPI is used only when the build has it (GRAINPULSE_MPI)
// and an MPI launcher started us: a plain `grainpulse sweep` never calls
// MPI_Init, so it runs the same on a machine without an MPI runtime.
//
// Each rank's main thread alone talks MPI (MPI_THREAD_FUNNELED) and sleeps
// between polls; the runs go on in worker threads. (Blocking MPI calls spin
// a core in Open MPI, which on a node shared with the runs would slow them.)
#pragma once

#include <string>
#include <vector>

#include "sweep/runner.hpp"

namespace gp::sweep {

struct Ranks {
  int rank = 0, size = 1;
  bool mpi = false;  // MPI was initialised (finish_ranks() must run)
};

bool built_with_mpi();
bool launched_by_mpi_launcher();  // the environment an MPI launcher sets (mpirun, srun with PMI/PMIx)
int launcher_world_size();        // the process count that environment gives (1 when none)
// Why `command` ("sweep", "figures") must not go on in a build without MPI that an MPI launcher started
// with several processes (each would do all the work), or "" when it may.
std::string mpi_launch_refusal(const std::string& command);

Ranks start_ranks();
void finish_ranks(const Ranks& r);
[[noreturn]] void abort_ranks(const Ranks& r, int code);

// Rank 0's value, on every rank.
std::string broadcast_string(const Ranks& r, const std::string& value);
int broadcast_int(const Ranks& r, int value);

// Rank 0 hands out `order` (ignored on other ranks) to every rank's `jobs` slots; the hooks' on_start,
// on_finish and tick run on rank 0 only. A stop on any rank (signal) stops every rank. Returns the stop
// signal (0 = every run finished). With one rank this is run_local().
int run_ranks(const Ranks& r, const std::vector<std::size_t>& order, int jobs, const SweepHooks& hooks);

}  // namespace gp::sweep
