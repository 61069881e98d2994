#include "sinks/h5md_writer.hpp"

#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <hdf5.h>

#include "model/column.hpp"
#include "observers/snapshot.hpp"
#include "run/checkpoint.hpp"
#include "run/program_version.hpp"
#include "run/simulation.hpp"
#include "sinks/atomic_file.hpp"
#include "sinks/checkpoint_io.hpp"
#include "sinks/h5_util.hpp"
#include "sinks/units.hpp"

namespace gp {

namespace {

// Failures carry HDF5's reason (e.g. "No space left on device"); the public
// methods prefix the file's path.
void check(herr_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error(what + " failed: " + h5::error_detail());
}

hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error(what + " failed: " + h5::error_detail());
  return id;
}

// Closes an HDF5 handle at scope exit.
struct Handle {
  hid_t id = -1;
  herr_t (*closer)(hid_t) = nullptr;
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), closer(c) {}
  ~Handle() {
    if (id >= 0 && closer) closer(id);
  }
  Handle(const Handle&) = delete;
  operator hid_t() const { return id; }
};

Handle group(hid_t parent, const std::string& name) {
  htri_t exists = H5Lexists(parent, name.c_str(), H5P_DEFAULT);
  if (exists > 0) return Handle(checked(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), "open group " + name), H5Gclose);
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl, 1);
  return Handle(checked(H5Gcreate2(parent, name.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT), "create group " + name), H5Gclose);
}

void attr_string(hid_t obj, const std::string& name, const std::string& value) { h5::write_string_attr(obj, name, value); }

// A string as a scalar dataset: attributes live in the object header, which caps what they hold;
// a record that grows with the column (the summary with its kinetic-energy profiles) goes here.
void dataset_string(hid_t parent, const std::string& name, const std::string& value) {
  const h5::Id type = h5::utf8_string_type(value);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle d(checked(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "dataset " + name), H5Dclose);
  check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, value.empty() ? "" : value.c_str()), "write dataset " + name);
}

void attr_strings(hid_t obj, const std::string& name, const std::vector<std::string>& values) {
  std::size_t len = 1;
  for (auto& v : values) len = std::max(len, v.size() + 1);
  std::vector<char> buf(len * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i) std::copy(values[i].begin(), values[i].end(), buf.begin() + i * len);
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, len);
  hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle a(checked(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), "attribute " + name), H5Aclose);
  check(H5Awrite(a, type, buf.data()), "write attribute " + name);
}

template <class T>
hid_t native_type();
template <>
hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <>
hid_t native_type<int>() { return H5T_NATIVE_INT; }
template <>
hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <>
hid_t native_type<std::uint8_t>() { return H5T_NATIVE_UINT8; }

void attr_ints(hid_t obj, const std::string& name, const std::vector<int>& values) {
  hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle a(checked(H5Acreate2(obj, name.c_str(), H5T_NATIVE_INT, space, H5P_DEFAULT, H5P_DEFAULT), "attribute " + name),
           H5Aclose);
  check(H5Awrite(a, H5T_NATIVE_INT, values.data()), "write attribute " + name);
}

// unit: the H5MD `unit` attribute (sinks/units.hpp) of a dimensionful quantity; none for indices and flags.
template <class T>
void dataset(hid_t parent, const std::string& name, const std::vector<T>& data, std::vector<hsize_t> dims = {},
             const char* unit = nullptr) {
  if (dims.empty()) dims = {hsize_t(data.size())};
  Handle space(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  hsize_t total = 1;
  for (auto d : dims) total *= d;
  if (total > 4096) {
    std::vector<hsize_t> chunk = dims;
    chunk[0] = std::min<hsize_t>(dims[0], std::max<hsize_t>(1, (1 << 16) / std::max<hsize_t>(1, total / dims[0])));
    H5Pset_chunk(dcpl, int(chunk.size()), chunk.data());
    // Shuffle then the fastest deflate: doubles' bytes grouped by significance compress at level 1
    // as well as unshuffled ones at level 4, in a fraction of the time (671 → 436 kB and 0.75× the
    // process time for a 1e4-grain chain, measured): closing run.h5 was a quarter of a small run.
    H5Pset_shuffle(dcpl);
    H5Pset_deflate(dcpl, 1);
  }
  Handle ds(checked(H5Dcreate2(parent, name.c_str(), native_type<T>(), space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                    "create dataset " + name),
            H5Dclose);
  if (total > 0) check(H5Dwrite(ds, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write " + name);
  if (unit) attr_string(ds, "unit", unit);
}

// An H5MD time-series element: group with step, time and value datasets.
template <class T>
void element(hid_t parent, const std::string& name, const std::vector<std::int64_t>& step, const std::vector<double>& time,
             const std::vector<T>& value, const char* unit) {
  Handle g = group(parent, name);
  dataset(g, "step", step);
  dataset(g, "time", time, {}, units::kTime);
  dataset(g, "value", value, {}, unit);
}

// An extendable [T][frame shape] element for snapshots ([T][N][dim] positions, [T][N] energies,
// [T][C] contact forces), appended one frame at a time.
struct SnapshotElement {
  hid_t group = -1, step = -1, time = -1, value = -1;
  hsize_t frames = 0;
  std::vector<hsize_t> shape;  // of one frame

  void create(hid_t parent, const std::string& name, std::vector<hsize_t> frame_shape, const char* unit) {
    shape = frame_shape;
    Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    H5Pset_create_intermediate_group(lcpl, 1);
    group = checked(H5Gcreate2(parent, name.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT), "create " + name);
    step = make(group, "step", {0}, {H5S_UNLIMITED}, {1024}, H5T_NATIVE_INT64);
    time = make(group, "time", {0}, {H5S_UNLIMITED}, {1024}, H5T_NATIVE_DOUBLE);
    std::vector<hsize_t> dims{0}, maxd{H5S_UNLIMITED}, chunk{1};
    for (hsize_t d : shape) dims.push_back(d), maxd.push_back(d), chunk.push_back(std::max<hsize_t>(d, 1));
    value = make(group, "value", dims, maxd, chunk, H5T_NATIVE_DOUBLE);
    attr_string(time, "unit", units::kTime);
    attr_string(value, "unit", unit);
  }
  bool open() const { return group >= 0; }
  static hid_t make(hid_t g, const char* nm, std::vector<hsize_t> dims, std::vector<hsize_t> maxd, std::vector<hsize_t> chunk,
                    hid_t type) {
    Handle space(H5Screate_simple(int(dims.size()), dims.data(), maxd.data()), H5Sclose);
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_chunk(dcpl, int(chunk.size()), chunk.data());
    if (dims.size() > 1) H5Pset_shuffle(dcpl), H5Pset_deflate(dcpl, 1);
    return checked(H5Dcreate2(g, nm, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), std::string("create ") + nm);
  }
  static void append(hid_t ds, hid_t type, const void* data, hsize_t index, std::vector<hsize_t> shape_one) {
    std::vector<hsize_t> dims = shape_one;
    dims[0] = index + 1;
    check(H5Dset_extent(ds, dims.data()), "extend snapshot");
    Handle fspace(H5Dget_space(ds), H5Sclose);
    std::vector<hsize_t> start(dims.size(), 0);
    start[0] = index;
    check(H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start.data(), nullptr, shape_one.data(), nullptr), "select");
    Handle mspace(H5Screate_simple(int(shape_one.size()), shape_one.data(), nullptr), H5Sclose);
    check(H5Dwrite(ds, type, mspace, fspace, H5P_DEFAULT, data), "write snapshot");
  }
  void append(std::int64_t st, double t, const std::vector<double>& v) {
    append(step, H5T_NATIVE_INT64, &st, frames, {1});
    append(time, H5T_NATIVE_DOUBLE, &t, frames, {1});
    std::vector<hsize_t> one{1};
    one.insert(one.end(), shape.begin(), shape.end());
    append(value, H5T_NATIVE_DOUBLE, v.data(), frames, one);
    ++frames;
  }
  void close() {
    for (hid_t* h : {&step, &time, &value})
      if (*h >= 0) H5Dclose(*h), *h = -1;
    if (group >= 0) H5Gclose(group), group = -1;
  }
};

}  // namespace

struct H5mdWriter::Impl {
  std::filesystem::path final_path, tmp_path;
  hid_t file = -1;
  SnapshotElement position, velocity, kinetic_energy, contact_force;  // the last two as [store] asks
  bool snapshots_open = false;
  const ColumnModel* model = nullptr;  // the run's column, for the per-grain and per-contact values of a frame

  void close_snapshots() {
    for (SnapshotElement* e : {&position, &velocity, &kinetic_energy, &contact_force}) e->close();
  }

  // Runs f, naming this file in any error.
  template <class F>
  void guarded(F&& f) {
    try {
      f();
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("{}: {}", final_path.string(), e.what()));
    }
  }
};

H5mdWriter::H5mdWriter(const std::filesystem::path& final_path) : impl_(std::make_unique<Impl>()) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by our exceptions
  impl_->final_path = final_path;
  impl_->tmp_path = temp_path_for(final_path);
  impl_->file = h5::create_file(impl_->tmp_path);
  if (impl_->file < 0)
    throw std::runtime_error(fmt::format("{}: cannot create HDF5 file: {}", impl_->tmp_path.string(), h5::error_detail()));
}

const std::filesystem::path& H5mdWriter::temp_path() const { return impl_->tmp_path; }

std::int64_t H5mdWriter::snapshot_frames() const { return std::int64_t(impl_->position.frames); }

void H5mdWriter::flush() {
  impl_->guarded([&] { check(H5Fflush(impl_->file, H5F_SCOPE_GLOBAL), "flush"); });
}

void H5mdWriter::append_snapshot_frame(std::int64_t step, double time, const std::vector<double>& position,
                                       const std::vector<double>& velocity) {
  if (!impl_->snapshots_open) return;
  impl_->guarded([&] {
    impl_->position.append(step, time, position);
    impl_->velocity.append(step, time, velocity);
    if (!impl_->kinetic_energy.open() && !impl_->contact_force.open()) return;
    // Derived from the stored state the way a reader would derive them: the same unpacking, the
    // model's masses, the snapshot's force law (observers/snapshot.hpp).
    const ColumnModel& m = *impl_->model;
    ColumnState s = make_rest_state(m);
    unpack_components(m, position, velocity, s);
    if (impl_->kinetic_energy.open()) {
      std::vector<double> ke(m.grain_count());
      for (std::size_t i = 0; i < ke.size(); ++i) ke[i] = 0.5 * m.mass[i] * speed2(s, i);
      impl_->kinetic_energy.append(step, time, ke);
    }
    if (impl_->contact_force.open()) impl_->contact_force.append(step, time, make_snapshot(m, s, true).force_total);
  });
}

H5mdWriter::~H5mdWriter() {
  if (impl_ && impl_->file >= 0) {
    impl_->close_snapshots();
    H5Fclose(impl_->file);
    std::error_code ec;
    std::filesystem::remove(impl_->tmp_path, ec);
  }
}

void H5mdWriter::write_static(const Simulation& sim) {
  impl_->guarded([&] { write_static_impl(sim); });
}

void H5mdWriter::write_static_impl(const Simulation& sim) {
  const hid_t f = impl_->file;
  const auto& m = sim.model();
  {
    Handle h5md = group(f, "h5md");
    attr_ints(h5md, "version", {1, 1});
    Handle author = group(h5md, "author");
    attr_string(author, "name", "grainpulse user");
    Handle creator = group(h5md, "creator");
    attr_string(creator, "name", "grainpulse");
    attr_string(creator, "version", fmt::format("{} ({})", program_version(), program_commit()));
    Handle units_module = group(h5md, "modules/units");  // H5MD units module 1.0: what the unit symbols mean
    attr_ints(units_module, "version", {1, 0});
    attr_string(units_module, "system", units::kSystem);
  }
  {
    Handle params = group(f, "parameters");
    attr_string(params, "scene", scene_to_toml(sim.scene()));
    attr_string(params, "scene_source", sim.scene().source_text);
    attr_string(params, "scene_name", sim.scene().source_name);
  }
  Handle col = group(f, "particles/column");
  {
    Handle box = group(col, "box");
    // H5MD 1.1: dimension is a scalar; boundary one string per component x, [y,] z: periodic across
    // the column, none along gravity. edges holds the box's side per component, where `none` makes
    // it a placeholder (the spec's word): the column's height r_c · rows, so a reader that draws the
    // box draws one around the grains. A box with no periodic component may omit edges: 1D does.
    h5::write_attr(box, "dimension", m.dimension);
    const double height = m.r_c * m.rows;
    if (m.dimension == 1) {
      attr_strings(box, "boundary", {"none"});
    } else if (m.dimension == 2) {
      attr_strings(box, "boundary", {"periodic", "none"});
      dataset(box, "edges", std::vector<double>{m.box_width, height}, {}, units::kLength);
    } else {
      attr_strings(box, "boundary", {"periodic", "periodic", "none"});
      dataset(box, "edges", std::vector<double>{m.box_width, m.box_breadth, height}, {}, units::kLength);
    }
  }
  const std::size_t N = m.grain_count();
  const hsize_t dim = hsize_t(m.dimension);
  const ColumnState rest = make_rest_state(m);
  std::vector<double> pos(N * dim), vel_unused(N * dim);
  pack_components(m, rest, pos, vel_unused);
  {
    Handle gs = group(col, "ground_state");
    dataset(gs, "position", pos, {hsize_t(N), dim}, units::kLength);
  }
  dataset(col, "mass", m.mass, {}, units::kMass);
  dataset(col, "present", m.present);
  {
    Handle gs = group(f, "observables/ground_state");
    std::vector<int> pairs(2 * m.contact_count());
    for (std::size_t c = 0; c < m.contact_count(); ++c) pairs[2 * c] = m.ca[c], pairs[2 * c + 1] = m.cb[c];
    dataset(gs, "contacts", pairs, {hsize_t(m.contact_count()), 2});
    dataset(gs, "overlap", m.delta0, {}, units::kLength);
    dataset(gs, "force", m.f0, {}, units::kForce);
    attr_string(gs, "note", "contact c joins grains contacts[c][0] (below/left) and contacts[c][1]; overlap = r_c - |r_b - r_a|");
  }
  const StoreDef& store = sim.scene().store;
  impl_->model = &m;
  if (store.snapshots) {
    impl_->position.create(col, "position", {hsize_t(N), dim}, units::kLength);
    impl_->velocity.create(col, "velocity", {hsize_t(N), dim}, units::kVelocity);
    impl_->snapshots_open = true;
  }
  if (store.snapshots && store.kinetic_energy) impl_->kinetic_energy.create(col, "kinetic_energy", {hsize_t(N)}, units::kEnergy);
  if (store.snapshots && store.contact_forces)
    impl_->contact_force.create(f, "observables/contacts/force", {hsize_t(m.contact_count())}, units::kForce);
}

void H5mdWriter::append_snapshot(const Simulation& sim) {
  if (!impl_->snapshots_open) return;
  const auto& m = sim.model();
  const auto& s = sim.state();
  const std::size_t N = m.grain_count(), dim = m.dimension;
  std::vector<double> pos(N * dim), vel(N * dim);
  pack_components(m, s, pos, vel);
  append_snapshot_frame(s.step, s.time, pos, vel);
}

void H5mdWriter::close(const Simulation& sim, const std::string& status, const std::string& summary_json) {
  impl_->guarded([&] { close_impl(sim, status, summary_json); });
}

void H5mdWriter::close_impl(const Simulation& sim, const std::string& status, const std::string& summary_json) {
  const hid_t f = impl_->file;
  // An interrupted run ends on a checkpoint of exactly where it stopped: `--resume` loses nothing.
  if (status == "interrupted") write_checkpoint_group(f, sim.checkpoint(), snapshot_frames());
  {
    const auto& tr = sim.front_track();
    std::vector<std::int64_t> step;
    std::vector<double> time, depth, speed, edge;
    std::vector<int> row;
    for (const auto& s : tr) {
      step.push_back(s.step);
      time.push_back(s.time);
      depth.push_back(s.depth);
      row.push_back(s.row);
      speed.push_back(s.speed);
      edge.push_back(s.edge);
    }
    Handle pf = group(f, "observables/pulse_front");
    element(pf, "depth", step, time, depth, units::kDepth);
    element(pf, "row", step, time, row, nullptr);
    element(pf, "speed", step, time, speed, units::kSpeed);
    element(pf, "leading_edge", step, time, edge, units::kDepth);
  }
  {
    const auto& es = sim.energies();
    std::vector<std::int64_t> step;
    std::vector<double> time, ke, ct, gr, tot, side;
    for (const auto& e : es) {
      step.push_back(e.step);
      time.push_back(e.time);
      ke.push_back(e.kinetic);
      ct.push_back(e.contact);
      gr.push_back(e.gravitational);
      tot.push_back(e.total);
      side.push_back(e.sideways_kinetic);
    }
    Handle eg = group(f, "observables/energy");
    element(eg, "kinetic", step, time, ke, units::kEnergy);
    element(eg, "contact", step, time, ct, units::kEnergy);
    element(eg, "gravitational", step, time, gr, units::kEnergy);
    element(eg, "total", step, time, tot, units::kEnergy);
    element(eg, "sideways_kinetic", step, time, side, units::kEnergy);
    attr_string(eg, "note", "energies relative to the ground state; injected energy in attribute 'injected'");
    hsize_t one = 1;
    Handle space(H5Screate_simple(1, &one, nullptr), H5Sclose);
    Handle a(H5Acreate2(eg, "injected", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    double inj = sim.injected_energy();
    H5Awrite(a, H5T_NATIVE_DOUBLE, &inj);
  }
  {
    auto prof = sim.speed_profile();
    std::vector<double> z, c, c0, arr;
    for (const auto& p : prof) z.push_back(p.depth), c.push_back(p.c), c0.push_back(p.c0), arr.push_back(p.arrival);
    Handle cz = group(f, "observables/c_of_z");
    dataset(cz, "depth", z, {}, units::kDepth);
    dataset(cz, "c", c, {}, units::kSpeed);
    dataset(cz, "c0", c0, {}, units::kSpeed);
    dataset(cz, "arrival", arr, {}, units::kTime);
    attr_string(cz, "units", "depth in grains (1D) or rows (2D) below the surface; c, c0 in the same per unit time");
    dataset(f, "observables/arrival_time", sim.arrival_times(), {}, units::kTime);
  }
  // [[sensor]]s: /observables/sensor_<k>/{velocity, force} (k from 1, as in the scene), with where they read.
  // store.sensors = false keeps them out of run.h5 (sounding.json still reads them from the run).
  for (std::size_t k = 0; sim.scene().store.sensors && k < sim.sensor_traces().size(); ++k) {
    const SensorTrace& t = sim.sensor_traces()[k];
    Handle sg = group(f, fmt::format("observables/sensor_{}", k + 1));
    element(sg, "velocity", t.step, t.time, t.velocity, units::kVelocity);
    element(sg, "force", t.step, t.time, t.force, units::kForce);
    dataset(sg, "grains", t.grains);
    h5::write_attr(sg, "depth", t.def.depth);
    h5::write_attr(sg, "x", t.x);
    h5::write_attr(sg, "y", t.y);
    attr_string(sg, "note", "mean vertical velocity of its grains; mean vertical contact force on them from the row "
                            "below, less the ground state's (positive: compressed)");
  }
  {
    Handle root(H5Gopen2(f, "/", H5P_DEFAULT), H5Gclose);
    attr_string(root, "status", status);
    attr_ints(root, "interrupted", {status == "interrupted" ? 1 : 0});
    // Equal hashes ⇔ bit-identical final states (tests/reliability compare runs by it).
    h5::write_attr(root, "state_hash", std::uint64_t(state_hash(sim.state())));
    Handle params = group(f, "parameters");
    dataset_string(params, "summary", summary_json);  // summary.json's text
  }
  impl_->close_snapshots();
  const herr_t closed = H5Fclose(f);
  impl_->file = -1;  // closed or not, the id is gone: the destructor must not close it again
  if (closed < 0) {
    std::error_code ec;
    std::filesystem::remove(impl_->tmp_path, ec);  // no half-written run.h5
    check(closed, "close " + impl_->tmp_path.string());
  }
  commit_temp(impl_->tmp_path, impl_->final_path);
}

void pack_components(const ColumnModel& m, const ColumnState& s, std::vector<double>& pos, std::vector<double>& vel) {
  const std::size_t N = m.grain_count(), dim = std::size_t(m.dimension);
  for (std::size_t i = 0; i < N; ++i) {
    std::size_t k = dim * i;
    if (dim >= 2) pos[k] = grain_x(m, s, i), vel[k] = s.vx[i], ++k;
    if (dim >= 3) pos[k] = grain_y(m, s, i), vel[k] = s.vy[i], ++k;
    pos[k] = grain_z(m, s, i), vel[k] = s.vz[i];
  }
}

void unpack_components(const ColumnModel& m, const std::vector<double>& pos, const std::vector<double>& vel, ColumnState& s) {
  const std::size_t N = m.grain_count(), dim = std::size_t(m.dimension);
  for (std::size_t i = 0; i < N; ++i) {
    std::size_t k = dim * i;
    if (dim >= 2) s.ux[i] = pos[k] - m.x0[i], s.vx[i] = vel[k], ++k;
    if (dim >= 3) s.uy[i] = pos[k] - m.y0[i], s.vy[i] = vel[k], ++k;
    s.uz[i] = pos[k] - m.z0[i], s.vz[i] = vel[k];
  }
}

}  // namespace gp
