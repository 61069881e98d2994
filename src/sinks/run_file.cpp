#include "sinks/run_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include <fmt/format.h>
#include <hdf5.h>

#include "sinks/h5_util.hpp"

namespace gp {

namespace fs = std::filesystem;
using h5::Id;

namespace {

[[noreturn]] void bad(const fs::path& p, const std::string& why) { throw RunFileError(fmt::format("{}: {}", p.string(), why)); }

hid_t open_checked(const fs::path& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::error_code ec;
  if (!fs::exists(path, ec)) bad(path, "no such file");
  if (fs::is_directory(path, ec)) bad(path, "is a folder, not a run.h5 file");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) bad(path, fmt::format("cannot read: {}", std::strerror(errno)));
  }
  const htri_t is = H5Fis_hdf5(path.c_str());
  if (is == 0) bad(path, "not an HDF5 file (expected a run.h5 written by grainpulse run)");
  if (is < 0) bad(path, fmt::format("cannot be read as HDF5 (truncated or corrupt?): {}", h5::error_detail()));
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) bad(path, fmt::format("HDF5 file cannot be opened (truncated or corrupt?): {}", h5::error_detail()));
  return f;
}

RunFileInfo inspect(hid_t f, const fs::path& path, bool unfinished) {
  RunFileInfo info;
  auto need = [&](const char* obj, const char* what) {
    if (!h5::exists(f, obj)) bad(path, fmt::format("missing {} ({}): not a complete grainpulse run file", obj, what));
  };
  if (!h5::exists(f, "/h5md")) bad(path, "not an H5MD file (no /h5md group); grainpulse writes H5MD 1.1");
  try {
    Id h5md(h5::checked(H5Gopen2(f, "/h5md", H5P_DEFAULT), "open /h5md"));
    auto version = h5::read_int_array_attr(h5md, "version");
    if (version.size() != 2 || version[0] != 1)
      bad(path, fmt::format("H5MD version {} is not 1.x", version.empty() ? std::string("?") : std::to_string(version[0])));
    if (!h5::exists(f, "/h5md/creator")) bad(path, "H5MD file without /h5md/creator: cannot tell who wrote it");
    Id creator(h5::checked(H5Gopen2(f, "/h5md/creator", H5P_DEFAULT), "open /h5md/creator"));
    const std::string name = h5::read_string_attr(creator, "name");
    if (name != "grainpulse") bad(path, fmt::format("written by '{}', not grainpulse", name));
    info.creator_version = h5::read_string_attr(creator, "version");

    need("/parameters", "the scene");
    Id params(h5::checked(H5Gopen2(f, "/parameters", H5P_DEFAULT), "open /parameters"));
    info.scene_toml = h5::read_string_attr(params, "scene");
    info.scene_name = h5::read_string_attr(params, "scene_name");
    info.scene_source = h5::read_string_attr(params, "scene_source");

    need("/particles/column/box", "the box");
    need("/particles/column/ground_state/position", "ground-state positions");
    need("/particles/column/mass", "grain masses");
    need("/particles/column/present", "void map");
    need("/observables/ground_state/contacts", "contact list");
    const auto pos = h5::dims_of(f, "/particles/column/ground_state/position");
    const auto mass = h5::dims_of(f, "/particles/column/mass");
    if (pos.size() != 2 || pos[1] < 1 || pos[1] > 3 || mass.size() != 1 || mass[0] != pos[0])
      bad(path, "ground-state positions and masses have inconsistent shapes");
    info.grains = std::size_t(pos[0]);
    info.dimension = int(pos[1]);
    // Read the datasets every reader needs, so truncation inside them shows here.
    (void)h5::read_vector<double>(f, "/particles/column/mass");
    (void)h5::read_vector<std::uint8_t>(f, "/particles/column/present");
    (void)h5::read_vector<double>(f, "/particles/column/ground_state/position");

    Id root(H5Gopen2(f, "/", H5P_DEFAULT));
    if (H5Aexists(root, "status") > 0) {
      info.status = h5::read_string_attr(root, "status");
      if (info.status != "completed" && info.status != "interrupted" && info.status != "failed")
        bad(path, fmt::format("unknown run status '{}'", info.status));
    } else if (!unfinished) {
      bad(path, "has no run status: the run that wrote it never closed it");
    }
    if (!unfinished || !info.status.empty()) {
      need("/observables/pulse_front/depth/value", "the pulse front track");
      need("/observables/energy/total/value", "energies");
    }
    if (h5::exists(f, "/particles/column/position/step")) {
      const auto d = h5::dims_of(f, "/particles/column/position/step");
      info.snapshot_frames = d.empty() ? 0 : std::int64_t(d[0]);
    }
    info.has_checkpoint = h5::exists(f, "/checkpoint");
  } catch (const RunFileError&) {
    throw;
  } catch (const std::exception& e) {
    bad(path, fmt::format("damaged grainpulse run file: {}", e.what()));
  }
  return info;
}

}  // namespace

RunFileInfo validate_run_file(const fs::path& path, bool unfinished) {
  Id f(open_checked(path));
  return inspect(f, path, unfinished);
}

std::optional<StoredCheckpoint> read_run_checkpoint(const fs::path& path, std::string* why) {
  Id f(open_checked(path));
  return read_checkpoint_group(f, why);
}

}  // namespace gp
