// `grainpulse sweep FILE --out DIR`: one scene swept over the values its [sweep]
// table lists, every run through `grainpulse run`'s own code path, locally on
// --jobs threads, under mpirun across ranks, or one --shard of a Slurm job array;
// `grainpulse sweep --merge DIR` joins the shards' rows. See src/sweep/.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace gp {

struct SweepOptions {
  std::string file;            // the sweep file
  std::string out_dir = "sweep";
  int jobs = 1;                // runs at a time per process (per rank under MPI)
  std::string shard;           // "k/N"; empty = from SLURM_ARRAY_TASK_ID/COUNT when set, else the whole sweep
  std::string merge_dir;       // --merge DIR
  bool quiet = false;
  bool list = false;           // --list: check the file and print its runs, run nothing
};

CLI::App* add_sweep_command(CLI::App& app, SweepOptions& opt);

// Exit code: 0 every run completed, 3 some run failed, 128 + signal when interrupted, 2 bad sweep
// file or a folder made from another sweep, 1 output problems (and --merge with runs missing).
int sweep_command(const SweepOptions& opt);

}  // namespace gp
