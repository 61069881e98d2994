#include "sinks/h5md_reader.hpp"
#include "sinks/run_file.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include "sinks/h5_util.hpp"

namespace gp {

namespace fs = std::filesystem;

struct RunFile::Impl {
  fs::path path;
  hid_t file = -1;
  int dim = 0;
  std::size_t n = 0, frames = 0;

  [[noreturn]] void fail(const std::string& why) const {
    throw RunFileError(fmt::format("{}: {}", path.string(), why));
  }
  bool has(const char* p) const { return H5Lexists(file, p, H5P_DEFAULT) > 0; }
  std::string string_attr(const char* obj, const char* name) const {
    if (H5Aexists_by_name(file, obj, name, H5P_DEFAULT) <= 0) fail(fmt::format("missing attribute {}@{}", obj, name));
    hid_t a = H5Aopen_by_name(file, obj, name, H5P_DEFAULT, H5P_DEFAULT);
    hid_t t = H5Aget_type(a);
    std::string out;
    if (H5Tget_class(t) == H5T_STRING && !H5Tis_variable_str(t)) {
      std::size_t len = H5Tget_size(t);
      std::string buf(len, '\0');
      H5Aread(a, t, buf.data());
      out = buf.c_str();
    } else {
      H5Tclose(t);
      H5Aclose(a);
      fail(fmt::format("attribute {}@{} is not a fixed-length string", obj, name));
    }
    H5Tclose(t);
    H5Aclose(a);
    return out;
  }
  std::vector<hsize_t> dims(const char* p) const {
    hid_t d = H5Dopen2(file, p, H5P_DEFAULT);
    if (d < 0) fail(fmt::format("cannot open dataset {}", p));
    hid_t s = H5Dget_space(d);
    int r = H5Sget_simple_extent_ndims(s);
    std::vector<hsize_t> out(std::max(r, 0));
    if (r > 0) H5Sget_simple_extent_dims(s, out.data(), nullptr);
    H5Sclose(s);
    H5Dclose(d);
    return out;
  }
  std::vector<double> read_all(const char* p) const {
    auto dd = dims(p);
    hsize_t total = 1;
    for (auto x : dd) total *= x;
    std::vector<double> out(total);
    hid_t d = H5Dopen2(file, p, H5P_DEFAULT);
    if (total && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) {
      H5Dclose(d);
      fail(fmt::format("cannot read {}", p));
    }
    H5Dclose(d);
    return out;
  }
};

RunFile::RunFile(const fs::path& path) : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  I.path = path;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  validate_run_file(path, /*unfinished=*/true);  // the detailed refusals: sinks/run_file.hpp
  if (!fs::exists(path)) I.fail("no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) I.fail("not an HDF5 file (corrupt, truncated or another format)");
  I.file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (I.file < 0) I.fail("cannot open as HDF5 (corrupt?)");
  if (!I.has("/h5md")) I.fail("not an H5MD file (no /h5md group)");
  if (!I.has("/h5md/creator") || I.string_attr("/h5md/creator", "name") != "grainpulse")
    I.fail("not written by grainpulse (/h5md/creator@name differs)");
  if (!I.has("/particles/column/ground_state/position")) I.fail("missing /particles/column/ground_state/position");
  auto gd = I.dims("/particles/column/ground_state/position");
  if (gd.size() != 2 || gd[1] < 1 || gd[1] > 3) I.fail("ground_state/position has an unexpected shape");
  I.n = gd[0];
  I.dim = int(gd[1]);
  if (I.has("/particles/column/position/value")) {
    auto pd = I.dims("/particles/column/position/value");
    if (pd.size() != 3 || pd[1] != I.n || pd[2] != hsize_t(I.dim)) I.fail("position snapshots have an unexpected shape");
    if (!I.has("/particles/column/velocity/value") || I.dims("/particles/column/velocity/value") != pd)
      I.fail("velocity snapshots missing or not matching positions");
    I.frames = pd[0];
  }
}

RunFile::~RunFile() {
  if (impl_ && impl_->file >= 0) H5Fclose(impl_->file);
}

const fs::path& RunFile::path() const { return impl_->path; }
std::string RunFile::scene_text() const { return impl_->string_attr("/parameters", "scene"); }
std::string RunFile::status() const { return impl_->string_attr("/", "status"); }
int RunFile::dimension() const { return impl_->dim; }
std::size_t RunFile::grains() const { return impl_->n; }
std::size_t RunFile::snapshot_count() const { return impl_->frames; }

void RunFile::read_snapshot(std::size_t k, double& time, std::int64_t& step, std::vector<double>& position,
                            std::vector<double>& velocity) const {
  const Impl& I = *impl_;
  if (k >= I.frames) I.fail(fmt::format("snapshot {} out of range ({} stored)", k, I.frames));
  auto read_row = [&](const char* p, hid_t type, void* out, hsize_t per_frame, int rank) {
    hid_t d = H5Dopen2(I.file, p, H5P_DEFAULT);
    hid_t fs_ = H5Dget_space(d);
    std::vector<hsize_t> start(rank, 0), count(rank, 1);
    start[0] = k;
    if (rank == 3) count[1] = I.n, count[2] = hsize_t(I.dim);
    H5Sselect_hyperslab(fs_, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
    hid_t ms = H5Screate_simple(1, &per_frame, nullptr);
    herr_t rc = H5Dread(d, type, ms, fs_, H5P_DEFAULT, out);
    H5Sclose(ms);
    H5Sclose(fs_);
    H5Dclose(d);
    if (rc < 0) I.fail(fmt::format("cannot read {} frame {}", p, k));
  };
  const hsize_t per = I.n * I.dim;
  position.resize(per);
  velocity.resize(per);
  read_row("/particles/column/position/value", H5T_NATIVE_DOUBLE, position.data(), per, 3);
  read_row("/particles/column/velocity/value", H5T_NATIVE_DOUBLE, velocity.data(), per, 3);
  read_row("/particles/column/position/time", H5T_NATIVE_DOUBLE, &time, 1, 1);
  read_row("/particles/column/position/step", H5T_NATIVE_INT64, &step, 1, 1);
}

bool RunFile::has(const std::string& dataset) const { return h5::exists(impl_->file, dataset); }
std::vector<double> RunFile::read_doubles(const std::string& dataset) const { return impl_->read_all(dataset.c_str()); }
std::string RunFile::unit_of(const std::string& dataset) const {
  if (H5Aexists_by_name(impl_->file, dataset.c_str(), "unit", H5P_DEFAULT) <= 0) return "";
  return impl_->string_attr(dataset.c_str(), "unit");
}

void RunFile::read_front(std::vector<double>& time, std::vector<double>& depth) const {
  if (!impl_->has("/observables/pulse_front/depth/value")) {
    time.clear();
    depth.clear();
    return;
  }
  time = impl_->read_all("/observables/pulse_front/depth/time");
  depth = impl_->read_all("/observables/pulse_front/depth/value");
}

}  // namespace gp
