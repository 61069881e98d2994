// Builds without MPI: one process, runs on --jobs threads.
#include <cstdlib>

#include "sweep/ranks.hpp"

namespace gp::sweep {

bool built_with_mpi() { return false; }
Ranks start_ranks() { return {}; }
void finish_ranks(const Ranks&) {}
void abort_ranks(const Ranks&, int code) { std::exit(code); }
std::string broadcast_string(const Ranks&, const std::string& value) { return value; }
int broadcast_int(const Ranks&, int value) { return value; }
int run_ranks(const Ranks&, const std::vector<std::size_t>& order, int jobs, const SweepHooks& hooks) {
  return run_local(order, jobs, hooks);
}

}  // namespace gp::sweep
