// Checks made before any stepping, so a run that cannot finish its outputs
// says so at once instead of after hours: is there room for run.h5?
#pragma once

#include <cstdint>
#include <filesystem>

namespace gp {

class Simulation;

// A lower bound on run.h5's size: the two contiguous checkpoint slots in full
// (any run may be interrupted, and then ends on a checkpoint), plus the
// position-like datasets (ground state, overlaps, forces, snapshot positions)
// at a quarter of their raw size (deflate does not do better on such doubles);
// everything else, which may deflate to almost nothing, counts as zero.
std::uint64_t min_run_file_bytes(const Simulation& sim, std::int64_t snapshot_frames);

// Throws std::runtime_error naming dir when its file system has less free
// space than `needed` bytes.
void require_free_space(const std::filesystem::path& dir, std::uint64_t needed);

}  // namespace gp
