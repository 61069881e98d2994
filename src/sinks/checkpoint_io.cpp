#include "sinks/checkpoint_io.hpp"

#include <array>
#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "sinks/atomic_file.hpp"
#include "sinks/h5_util.hpp"

namespace gp {

namespace {

using h5::Id;

constexpr const char* kRoot = "checkpoint";
// A whole 1-D dataset, chunked and lightly compressed when large.
template <class T, class A>
void write_vector(hid_t group, const char* name, const std::vector<T, A>& v) {
  hsize_t n = v.size();
  Id space(H5Screate_simple(1, &n, nullptr));
  Id dcpl(H5Pcreate(H5P_DATASET_CREATE));
  if (n > 4096) {
    hsize_t chunk = 4096;
    H5Pset_chunk(dcpl, 1, &chunk);
    H5Pset_shuffle(dcpl);
    H5Pset_deflate(dcpl, 1);
  }
  Id ds(h5::checked(H5Dcreate2(group, name, h5::type_of<T>(), space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                    fmt::format("create checkpoint {}", name)));
  if (n > 0)
    h5::check(H5Dwrite(ds, h5::type_of<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), fmt::format("write checkpoint {}", name));
}

// One field of every record, as a column for a dataset.
template <class T, class Record, class F>
std::vector<T> column(const std::vector<Record>& v, F f) {
  std::vector<T> out;
  out.reserve(v.size());
  for (const auto& x : v) out.push_back(f(x));
  return out;
}

// A record column that must hold exactly n entries.
template <class T>
std::vector<T> exactly(hid_t group, const char* name, std::size_t n) {
  std::vector<T> all = h5::read_vector<T>(group, name);
  if (all.size() != n) throw std::runtime_error(fmt::format("{} holds {} entries instead of {}", name, all.size(), n));
  return all;
}

void write_stats(hid_t obj, const SimulationStats& st) {
  h5::write_attr(obj, "grain_steps", std::int64_t(st.grain_steps));
  h5::write_attr(obj, "grain_steps_effective", std::int64_t(st.grain_steps_effective));
  h5::write_attr(obj, "wall_build_s", st.wall_build_s);
  h5::write_attr(obj, "wall_step_s", st.wall_step_s);
  h5::write_attr(obj, "energy_drift_max", st.energy_drift_max);
  h5::write_attr(obj, "energy_drift_final", st.energy_drift_final);
  h5::write_attr(obj, "ground_state_residual", st.ground_state_residual);
  h5::write_attr(obj, "sideways_ke_max", st.sideways_ke_max);
  h5::write_attr(obj, "symmetry_broken_time", st.symmetry_broken_time);
}
SimulationStats read_stats(hid_t obj) {
  SimulationStats st;
  st.grain_steps = h5::read_attr<std::int64_t>(obj, "grain_steps");
  st.grain_steps_effective = h5::read_attr<std::int64_t>(obj, "grain_steps_effective");
  st.wall_build_s = h5::read_attr<double>(obj, "wall_build_s");
  st.wall_step_s = h5::read_attr<double>(obj, "wall_step_s");
  st.energy_drift_max = h5::read_attr<double>(obj, "energy_drift_max");
  st.energy_drift_final = h5::read_attr<double>(obj, "energy_drift_final");
  st.ground_state_residual = h5::read_attr<double>(obj, "ground_state_residual");
  st.sideways_ke_max = h5::read_attr<double>(obj, "sideways_ke_max");
  st.symmetry_broken_time = h5::read_attr<double>(obj, "symmetry_broken_time");
  return st;
}

// /checkpoint/recorders/velocity/vz_K (attrs depth, grain, interval) and
// /checkpoint/recorders/kinetic_profiles/ke_K (attrs requested_time, time): only when the scene recorded.
void write_recorders(hid_t root, const Checkpoint& c) {
  if (c.velocity_traces.empty() && c.kinetic_profiles.empty()) return;
  Id g(h5::checked(H5Gcreate2(root, "recorders", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create checkpoint/recorders"));
  Id gv(h5::checked(H5Gcreate2(g, "velocity", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create checkpoint/recorders/velocity"));
  h5::write_attr(gv, "count", std::int64_t(c.velocity_traces.size()));
  for (std::size_t k = 0; k < c.velocity_traces.size(); ++k) {
    const auto& t = c.velocity_traces[k];
    const std::string name = fmt::format("vz_{}", k);
    write_vector(gv, name.c_str(), t.vz);
    Id ds(h5::checked(H5Dopen2(gv, name.c_str(), H5P_DEFAULT), "open " + name));
    h5::write_attr(ds, "depth", t.depth);
    h5::write_attr(ds, "grain", t.grain);
    h5::write_attr(ds, "interval", t.interval);
  }
  Id gk(h5::checked(H5Gcreate2(g, "kinetic_profiles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                    "create checkpoint/recorders/kinetic_profiles"));
  h5::write_attr(gk, "count", std::int64_t(c.kinetic_profiles.size()));
  for (std::size_t k = 0; k < c.kinetic_profiles.size(); ++k) {
    const auto& p = c.kinetic_profiles[k];
    const std::string name = fmt::format("ke_{}", k);
    write_vector(gk, name.c_str(), p.ke_by_depth);
    Id ds(h5::checked(H5Dopen2(gk, name.c_str(), H5P_DEFAULT), "open " + name));
    h5::write_attr(ds, "requested_time", p.requested_time);
    h5::write_attr(ds, "time", p.time);
  }
}

void read_recorders(hid_t root, Checkpoint& c) {
  if (H5Lexists(root, "recorders", H5P_DEFAULT) <= 0) return;
  Id gv(h5::checked(H5Gopen2(root, "recorders/velocity", H5P_DEFAULT), "open checkpoint/recorders/velocity"));
  c.velocity_traces.resize(std::size_t(h5::read_attr<std::int64_t>(gv, "count")));
  for (std::size_t k = 0; k < c.velocity_traces.size(); ++k) {
    auto& t = c.velocity_traces[k];
    const std::string name = fmt::format("vz_{}", k);
    t.vz = h5::read_vector<double>(gv, name.c_str());
    Id ds(h5::checked(H5Dopen2(gv, name.c_str(), H5P_DEFAULT), "open " + name));
    t.depth = h5::read_attr<double>(ds, "depth");
    t.grain = h5::read_attr<int>(ds, "grain");
    t.interval = h5::read_attr<double>(ds, "interval");
  }
  Id gk(h5::checked(H5Gopen2(root, "recorders/kinetic_profiles", H5P_DEFAULT), "open checkpoint/recorders/kinetic_profiles"));
  c.kinetic_profiles.resize(std::size_t(h5::read_attr<std::int64_t>(gk, "count")));
  for (std::size_t k = 0; k < c.kinetic_profiles.size(); ++k) {
    auto& p = c.kinetic_profiles[k];
    const std::string name = fmt::format("ke_{}", k);
    p.ke_by_depth = h5::read_vector<double>(gk, name.c_str());
    Id ds(h5::checked(H5Dopen2(gk, name.c_str(), H5P_DEFAULT), "open " + name));
    p.requested_time = h5::read_attr<double>(ds, "requested_time");
    p.time = h5::read_attr<double>(ds, "time");
  }
}

StoredCheckpoint read_group(hid_t root) {
  StoredCheckpoint out;
  Checkpoint& c = out.checkpoint;
  c.state.step = h5::read_attr<std::int64_t>(root, "step");
  c.state.time = h5::read_attr<double>(root, "time");
  c.state.active_from = h5::read_attr<int>(root, "active_from");
  c.state.substep = h5::read_attr<double>(root, "substep");
  c.front_row = h5::read_attr<int>(root, "front_row");
  c.deepest = h5::read_attr<double>(root, "deepest");
  c.edge_noise = h5::read_attr<double>(root, "edge_noise");
  c.model_hash = h5::read_attr<std::uint64_t>(root, "model_hash");
  c.state_hash = h5::read_attr<std::uint64_t>(root, "state_hash");
  c.observer_hash = h5::read_attr<std::uint64_t>(root, "observer_hash");
  c.stats = read_stats(root);
  out.snapshot_frames = h5::read_attr<std::int64_t>(root, "snapshot_frames");
  for (const StateArray& a : kStateArrays)
    if (H5Lexists(root, a.name, H5P_DEFAULT) > 0) {
      const std::vector<double> v = h5::read_vector<double>(root, a.name);
      (c.state.*a.member).assign(v.begin(), v.end());
    }

  const auto nf = std::size_t(h5::read_attr<std::int64_t>(root, "front_samples"));
  const auto ne = std::size_t(h5::read_attr<std::int64_t>(root, "energy_samples"));
  {
    Id g(h5::checked(H5Gopen2(root, "front", H5P_DEFAULT), "open checkpoint/front"));
    auto step = exactly<std::int64_t>(g, "step", nf);
    auto time = exactly<double>(g, "time", nf), depth = exactly<double>(g, "depth", nf), speed = exactly<double>(g, "speed", nf);
    auto row = exactly<int>(g, "row", nf);
    auto edge = exactly<double>(g, "edge", nf);
    c.front_track.resize(nf);
    for (std::size_t i = 0; i < nf; ++i) c.front_track[i] = {step[i], time[i], depth[i], row[i], speed[i], edge[i]};
  }
  {
    Id g(h5::checked(H5Gopen2(root, "energy", H5P_DEFAULT), "open checkpoint/energy"));
    auto step = exactly<std::int64_t>(g, "step", ne);
    auto time = exactly<double>(g, "time", ne), ke = exactly<double>(g, "kinetic", ne), ct = exactly<double>(g, "contact", ne);
    auto gr = exactly<double>(g, "gravitational", ne), tot = exactly<double>(g, "total", ne);
    auto side = exactly<double>(g, "sideways_kinetic", ne);
    c.energies.resize(ne);
    for (std::size_t i = 0; i < ne; ++i) c.energies[i] = {step[i], time[i], ke[i], ct[i], gr[i], tot[i], side[i]};
  }
  if (state_hash(c.state) != c.state_hash) throw std::runtime_error("the state does not match its stored hash (corrupt)");
  read_recorders(root, c);
  if (observer_hash(c) != c.observer_hash)
    throw std::runtime_error("the front track / energies / recorder samples do not match their stored hash (corrupt)");
  return out;
}

// Forces a closed file's bytes (or a folder's entries) to the disk.
void sync_path(const std::filesystem::path& p, int flags) {
  const int fd = ::open(p.c_str(), flags);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void write_checkpoint_group(hid_t file, const Checkpoint& c, std::int64_t snapshot_frames) {
  Id root(h5::checked(H5Gcreate2(file, kRoot, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create /checkpoint"));
  for (const StateArray& a : kStateArrays)
    if (!(c.state.*a.member).empty()) write_vector(root, a.name, c.state.*a.member);
  {
    Id g(h5::checked(H5Gcreate2(root, "front", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create checkpoint/front"));
    const auto& t = c.front_track;
    write_vector(g, "step", column<std::int64_t>(t, [](const FrontSample& s) { return s.step; }));
    write_vector(g, "time", column<double>(t, [](const FrontSample& s) { return s.time; }));
    write_vector(g, "depth", column<double>(t, [](const FrontSample& s) { return s.depth; }));
    write_vector(g, "row", column<int>(t, [](const FrontSample& s) { return s.row; }));
    write_vector(g, "speed", column<double>(t, [](const FrontSample& s) { return s.speed; }));
    write_vector(g, "edge", column<double>(t, [](const FrontSample& s) { return s.edge; }));
  }
  {
    Id g(h5::checked(H5Gcreate2(root, "energy", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create checkpoint/energy"));
    const auto& e = c.energies;
    write_vector(g, "step", column<std::int64_t>(e, [](const EnergySample& s) { return s.step; }));
    write_vector(g, "time", column<double>(e, [](const EnergySample& s) { return s.time; }));
    write_vector(g, "kinetic", column<double>(e, [](const EnergySample& s) { return s.kinetic; }));
    write_vector(g, "contact", column<double>(e, [](const EnergySample& s) { return s.contact; }));
    write_vector(g, "gravitational", column<double>(e, [](const EnergySample& s) { return s.gravitational; }));
    write_vector(g, "total", column<double>(e, [](const EnergySample& s) { return s.total; }));
    write_vector(g, "sideways_kinetic", column<double>(e, [](const EnergySample& s) { return s.sideways_kinetic; }));
  }
  write_recorders(root, c);
  h5::write_attr(root, "step", std::int64_t(c.state.step));
  h5::write_attr(root, "time", c.state.time);
  h5::write_attr(root, "active_from", c.state.active_from);
  h5::write_attr(root, "substep", c.state.substep);
  h5::write_attr(root, "front_row", c.front_row);
  h5::write_attr(root, "deepest", c.deepest);
  h5::write_attr(root, "edge_noise", c.edge_noise);
  h5::write_attr(root, "front_samples", std::int64_t(c.front_track.size()));
  h5::write_attr(root, "energy_samples", std::int64_t(c.energies.size()));
  h5::write_attr(root, "snapshot_frames", snapshot_frames);
  h5::write_attr(root, "model_hash", c.model_hash);
  h5::write_attr(root, "observer_hash", c.observer_hash);
  h5::write_attr(root, "state_hash", c.state_hash);
  write_stats(root, c.stats);
}

std::optional<StoredCheckpoint> read_checkpoint_group(hid_t file, std::string* why) {
  auto say = [&](const std::string& s) {
    if (why) *why = s;
  };
  if (H5Lexists(file, kRoot, H5P_DEFAULT) <= 0) {
    say("it holds no checkpoint");
    return std::nullopt;
  }
  try {
    Id root(h5::checked(H5Gopen2(file, kRoot, H5P_DEFAULT), "open /checkpoint"));
    return read_group(root);
  } catch (const std::exception& e) {
    say(fmt::format("its checkpoint is damaged: {}", e.what()));
  }
  return std::nullopt;
}

std::filesystem::path checkpoint_file_for(const std::filesystem::path& run_h5) {
  return run_h5.parent_path() / ".checkpoint.h5";
}

void write_checkpoint_file(const std::filesystem::path& path, const Scene& scene, const Checkpoint& c,
                           std::int64_t snapshot_frames) {
  const std::filesystem::path tmp = temp_path_for(path);
  try {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t f = h5::checked(h5::create_file(tmp), "create");
    try {
      Id h5md(h5::checked(H5Gcreate2(f, "h5md", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create /h5md"));
      Id creator(h5::checked(H5Gcreate2(h5md, "creator", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create /h5md/creator"));
      h5::write_string_attr(creator, "name", "grainpulse");
      h5::write_string_attr(creator, "version", "0.1.0");
      Id params(h5::checked(H5Gcreate2(f, "parameters", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create /parameters"));
      h5::write_string_attr(params, "scene", scene_to_toml(scene));
      h5::write_string_attr(params, "scene_name", scene.source_name);
      h5::write_string_attr(params, "scene_source", scene.source_text);
      write_checkpoint_group(f, c, snapshot_frames);
    } catch (...) {
      H5Fclose(f);
      throw;
    }
    h5::check(H5Fclose(f), "close");
    sync_path(tmp, O_RDONLY);
    (void)read_checkpoint_file(tmp);  // proof it reads back before it replaces the previous one
    commit_temp(tmp, path);
    sync_path(path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path(), O_RDONLY | O_DIRECTORY);
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(fmt::format("{}: checkpoint not written (the previous one is kept): {}", path.string(), e.what()));
  }
}

CheckpointFile read_checkpoint_file(const std::filesystem::path& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  auto bad = [&](const std::string& why) { return std::runtime_error(fmt::format("{}: {}", path.string(), why)); };
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw bad("no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw bad("not an HDF5 file");
  Id f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!f.valid()) throw bad(fmt::format("cannot be opened (truncated or corrupt?): {}", h5::error_detail()));
  CheckpointFile out;
  try {
    Id creator(h5::checked(H5Gopen2(f, "/h5md/creator", H5P_DEFAULT), "open /h5md/creator"));
    const std::string name = h5::read_string_attr(creator, "name");
    if (name != "grainpulse") throw std::runtime_error(fmt::format("written by '{}'", name));
    out.creator_version = h5::read_string_attr(creator, "version");
    Id params(h5::checked(H5Gopen2(f, "/parameters", H5P_DEFAULT), "open /parameters"));
    out.scene_toml = h5::read_string_attr(params, "scene");
    out.scene_name = h5::read_string_attr(params, "scene_name");
    out.scene_source = h5::read_string_attr(params, "scene_source");
  } catch (const std::exception& e) {
    throw bad(fmt::format("not a grainpulse checkpoint: {}", e.what()));
  }
  std::string why;
  auto ck = read_checkpoint_group(f, &why);
  if (!ck) throw bad(why);
  out.checkpoint = std::move(*ck);
  return out;
}

}  // namespace gp
