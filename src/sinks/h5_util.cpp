#include "sinks/h5_util.hpp"

#include <fmt/format.h>

namespace gp::h5 {

namespace {
herr_t collect(unsigned n, const H5E_error2_t* e, void* out) {
  auto& msgs = *static_cast<std::vector<std::string>*>(out);
  if (e->desc) msgs.emplace_back(e->desc);
  return 0;
}
}  // namespace

std::string error_detail() {
  std::vector<std::string> msgs;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect, &msgs);
  // System-call failures read "... errno = 28, error message = 'No space left on device', ...".
  for (const auto& m : msgs) {
    const auto at = m.find("error message = '");
    if (at == std::string::npos) continue;
    const auto from = at + 17, to = m.find('\'', from);
    return m.substr(from, to == std::string::npos ? std::string::npos : to - from);
  }
  return msgs.empty() ? std::string("HDF5 error") : msgs.back();
}

void fail(const std::string& what) { throw std::runtime_error(fmt::format("{}: {}", what, error_detail())); }

void Id::reset() {
  if (id_ < 0) return;
  switch (H5Iget_type(id_)) {
    case H5I_FILE: H5Fclose(id_); break;
    case H5I_GROUP: H5Gclose(id_); break;
    case H5I_DATASET: H5Dclose(id_); break;
    case H5I_ATTR: H5Aclose(id_); break;
    case H5I_DATASPACE: H5Sclose(id_); break;
    case H5I_DATATYPE: H5Tclose(id_); break;
    case H5I_GENPROP_LST: H5Pclose(id_); break;
    default: break;
  }
  id_ = -1;
}

hid_t create_file(const std::filesystem::path& path) {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  return f;
}

bool exists(hid_t loc, const std::string& path) {
  // H5Lexists needs every intermediate link to exist: walk the path.
  std::size_t pos = path.front() == '/' ? 1 : 0;
  while (pos <= path.size()) {
    std::size_t next = path.find('/', pos);
    if (next == std::string::npos) next = path.size();
    const std::string prefix = path.substr(0, next);
    if (H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    pos = next + 1;
  }
  return true;
}

Id open_or_create_group(hid_t parent, const std::string& name) {
  if (H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0)
    return Id(checked(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), "open group " + name));
  return Id(checked(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create group " + name));
}

template <class T>
void write_attr(hid_t obj, const std::string& name, const T& value) {
  Id a;
  if (H5Aexists(obj, name.c_str()) > 0) {
    a = Id(checked(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open attribute " + name));
  } else {
    Id space(H5Screate(H5S_SCALAR));
    a = Id(checked(H5Acreate2(obj, name.c_str(), type_of<T>(), space, H5P_DEFAULT, H5P_DEFAULT), "create attribute " + name));
  }
  check(H5Awrite(a, type_of<T>(), &value), "write attribute " + name);
}

template <class T>
T read_attr(hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) <= 0) throw std::runtime_error(fmt::format("attribute '{}' is missing", name));
  Id a(checked(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open attribute " + name));
  Id space(H5Aget_space(a));
  if (H5Sget_simple_extent_npoints(space) != 1) throw std::runtime_error(fmt::format("attribute '{}' is not a scalar", name));
  T value{};
  check(H5Aread(a, type_of<T>(), &value), "read attribute " + name);
  return value;
}

template void write_attr<double>(hid_t, const std::string&, const double&);
template void write_attr<int>(hid_t, const std::string&, const int&);
template void write_attr<std::int64_t>(hid_t, const std::string&, const std::int64_t&);
template void write_attr<std::uint64_t>(hid_t, const std::string&, const std::uint64_t&);
template double read_attr<double>(hid_t, const std::string&);
template int read_attr<int>(hid_t, const std::string&);
template std::int64_t read_attr<std::int64_t>(hid_t, const std::string&);
template std::uint64_t read_attr<std::uint64_t>(hid_t, const std::string&);

Id utf8_string_type(const std::string& value) {
  Id type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  H5Tset_cset(type, H5T_CSET_UTF8);
  return type;
}

void write_string_attr(hid_t obj, const std::string& name, const std::string& value) {
  const Id type = utf8_string_type(value);
  Id space(H5Screate(H5S_SCALAR));
  Id a(checked(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), "attribute " + name));
  check(H5Awrite(a, type, value.empty() ? "" : value.c_str()), "write attribute " + name);
}

std::string read_string_attr(hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) <= 0) throw std::runtime_error(fmt::format("attribute '{}' is missing", name));
  Id a(checked(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open attribute " + name));
  Id type(H5Aget_type(a));
  if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) > 0)
    throw std::runtime_error(fmt::format("attribute '{}' is not a fixed-length string", name));
  Id space(H5Aget_space(a));
  if (H5Sget_simple_extent_npoints(space) != 1) throw std::runtime_error(fmt::format("attribute '{}' is not a scalar", name));
  const std::size_t n = H5Tget_size(type);
  std::string buf(n, '\0');
  check(H5Aread(a, type, buf.data()), "read attribute " + name);
  buf.resize(std::min(buf.find('\0'), buf.size()));
  return buf;
}

std::vector<int> read_int_array_attr(hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) <= 0) throw std::runtime_error(fmt::format("attribute '{}' is missing", name));
  Id a(checked(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open attribute " + name));
  Id type(H5Aget_type(a));
  if (H5Tget_class(type) != H5T_INTEGER) throw std::runtime_error(fmt::format("attribute '{}' is not an integer array", name));
  Id space(H5Aget_space(a));
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0 || n > 1024) throw std::runtime_error(fmt::format("attribute '{}' has an unexpected shape", name));
  std::vector<int> v(static_cast<std::size_t>(n));
  check(H5Aread(a, H5T_NATIVE_INT, v.data()), "read attribute " + name);
  return v;
}

std::vector<hsize_t> dims_of(hid_t parent, const std::string& name) {
  Id ds(checked(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "open dataset " + name));
  Id space(H5Dget_space(ds));
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) fail("shape of " + name);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

template <class T>
std::vector<T> read_vector(hid_t parent, const std::string& name) {
  Id ds(checked(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "open dataset " + name));
  Id space(H5Dget_space(ds));
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) fail("size of " + name);
  std::vector<T> v(static_cast<std::size_t>(n));
  if (n > 0) check(H5Dread(ds, type_of<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "read " + name);
  return v;
}

template std::vector<double> read_vector<double>(hid_t, const std::string&);
template std::vector<int> read_vector<int>(hid_t, const std::string&);
template std::vector<std::int64_t> read_vector<std::int64_t>(hid_t, const std::string&);
template std::vector<std::uint8_t> read_vector<std::uint8_t>(hid_t, const std::string&);

}  // namespace gp::h5

namespace gp::h5 {
namespace {
// HDF5 closes files left open in an atexit handler; after a failed write (a
// full disk) HDF5 1.10 crashes there (SIGSEGV in H5F__close_cb, after our
// error message was printed). We close every file we finish ourselves, so the
// handler is not needed: opt out before the library initialises.
const int kNoAtexit = (H5dont_atexit(), 0);
}  // namespace
}  // namespace gp::h5
