// Small HDF5 helpers for the checkpoint and run-file readers: an RAII handle,
// typed scalar attributes, 1-D datasets, and the library's own reason for a
// failure (e.g. "No space left on device"), which its error stack holds.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <filesystem>
#include <string>
#include <vector>

#include <hdf5.h>

namespace gp::h5 {

// The innermost HDF5 error message, preferring the OS reason (errno text) when
// the failure came from a system call. Call it right after the failing call:
// the next HDF5 call clears the error stack.
std::string error_detail();

// Throws std::runtime_error("what: detail").
[[noreturn]] void fail(const std::string& what);
inline void check(herr_t rc, const std::string& what) {
  if (rc < 0) fail(what);
}
inline hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) fail(what);
  return id;
}

// Closes an HDF5 identifier at scope exit (H5Oclose / H5Aclose / ... by kind).
class Id {
 public:
  Id() = default;
  explicit Id(hid_t id) : id_(id) {}
  ~Id() { reset(); }
  Id(Id&& o) noexcept : id_(o.id_) { o.id_ = -1; }
  Id& operator=(Id&& o) noexcept {
    if (this != &o) reset(), id_ = o.id_, o.id_ = -1;
    return *this;
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset();

 private:
  hid_t id_ = -1;
};

template <class T>
hid_t type_of();
template <> inline hid_t type_of<double>() { return H5T_NATIVE_DOUBLE; }
template <> inline hid_t type_of<int>() { return H5T_NATIVE_INT; }
template <> inline hid_t type_of<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> inline hid_t type_of<std::uint64_t>() { return H5T_NATIVE_UINT64; }
template <> inline hid_t type_of<std::uint8_t>() { return H5T_NATIVE_UINT8; }

// Creates (truncates) a file in the HDF5 1.8 format or later, whose dense attribute storage holds
// attributes beyond the original format's 64 KiB (a run's summary with its recorded profiles, a long
// scene text). Returns a negative id on failure, like H5Fcreate.
hid_t create_file(const std::filesystem::path& path);

bool exists(hid_t loc, const std::string& path);  // every component of the path exists
Id open_or_create_group(hid_t parent, const std::string& name);

// Scalar attributes (created on first write, overwritten in place after).
template <class T>
void write_attr(hid_t obj, const std::string& name, const T& value);
template <class T>
T read_attr(hid_t obj, const std::string& name);  // throws naming the attribute if absent or of another shape
std::string read_string_attr(hid_t obj, const std::string& name);
// A scalar string attribute as read_string_attr reads it: fixed length, NUL-terminated, UTF-8.
void write_string_attr(hid_t obj, const std::string& name, const std::string& value);
// That string type, sized for value (also for a scalar string dataset).
Id utf8_string_type(const std::string& value);
std::vector<int> read_int_array_attr(hid_t obj, const std::string& name);

// Whole 1-D datasets.
template <class T>
std::vector<T> read_vector(hid_t parent, const std::string& name);
std::vector<hsize_t> dims_of(hid_t parent, const std::string& name);

}  // namespace gp::h5
