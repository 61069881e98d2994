#include "cli/preflight.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <sys/statvfs.h>

#include <fmt/format.h>

#include "run/simulation.hpp"

namespace gp {

std::uint64_t min_run_file_bytes(const Simulation& sim, std::int64_t snapshot_frames) {
  const auto& m = sim.model();
  const std::uint64_t N = m.grain_count(), C = m.contact_count(), dim = std::uint64_t(m.dimension);
  // Only data whose bytes vary (positions, overlaps, forces) count: masses, the
  // void map, contact pairs and resting velocities may deflate to almost nothing.
  std::uint64_t compressible = N * dim * 8 + C * (8 + 8);
  compressible += std::uint64_t(std::max<std::int64_t>(snapshot_frames, 0)) * N * dim * 8;
  // Checkpoints: two slots of u, v, a (and Gear's b), uncompressed and contiguous.
  const std::uint64_t arrays = 3 * dim + (sim.scene().integrator.method == Method::Gear3 ? dim : 0);
  const std::uint64_t contiguous = 2 * arrays * N * 8;
  return contiguous + compressible / 4;
}

void require_free_space(const std::filesystem::path& dir, std::uint64_t needed) {
  struct statvfs st {};
  if (::statvfs(dir.c_str(), &st) != 0)
    throw std::runtime_error(fmt::format("{}: cannot query free space: {}", dir.string(), std::strerror(errno)));
  const std::uint64_t free_bytes = std::uint64_t(st.f_bavail) * st.f_frsize;
  if (free_bytes < needed)
    throw std::runtime_error(fmt::format(
        "{}: not enough free space for run.h5: it needs at least {:.1f} MB, the file system has {:.1f} MB free",
        dir.string(), needed / 1e6, free_bytes / 1e6));
}

}  // namespace gp
