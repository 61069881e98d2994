#include "h5_compare.hpp"

#include <stdexcept>

#include <hdf5.h>

#include "sinks/h5_util.hpp"

namespace gp::test {

namespace fs = std::filesystem;

namespace {

struct Visit {
  hid_t file;
  std::string prefix;
  std::map<std::string, std::vector<unsigned char>>* out;
};

herr_t on_object(hid_t loc, const char* name, const H5O_info_t* info, void* data) {
  auto& v = *static_cast<Visit*>(data);
  if (info->type != H5O_TYPE_DATASET) return 0;
  const std::string path = v.prefix + "/" + name;
  h5::Id ds(H5Dopen2(loc, name, H5P_DEFAULT));
  h5::Id type(H5Dget_type(ds));
  h5::Id space(H5Dget_space(ds));
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<unsigned char> bytes(std::size_t(n) * H5Tget_size(type));
  if (n > 0 && H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0) return -1;
  (*v.out)[path] = std::move(bytes);
  return 0;
}

}  // namespace

std::map<std::string, std::vector<unsigned char>> read_datasets(const fs::path& file, const std::vector<std::string>& groups) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  h5::Id f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!f.valid()) throw std::runtime_error(file.string() + ": cannot open");
  std::map<std::string, std::vector<unsigned char>> out;
  for (const auto& g : groups) {
    if (!h5::exists(f, g)) continue;
    h5::Id grp(H5Gopen2(f, g.c_str(), H5P_DEFAULT));
    Visit v{f, g, &out};
    if (H5Ovisit2(grp, H5_INDEX_NAME, H5_ITER_INC, on_object, &v, H5O_INFO_BASIC) < 0)
      throw std::runtime_error(file.string() + ": cannot read datasets under " + g);
  }
  return out;
}

std::string compare_datasets(const fs::path& a, const fs::path& b, const std::vector<std::string>& groups) {
  auto da = read_datasets(a, groups), db = read_datasets(b, groups);
  if (da.empty()) return "no datasets in " + a.string();
  for (const auto& [name, bytes] : da) {
    auto it = db.find(name);
    if (it == db.end()) return name + " missing from " + b.string();
    if (it->second.size() != bytes.size())
      return name + " differs in size (" + std::to_string(bytes.size()) + " vs " + std::to_string(it->second.size()) + " bytes)";
    if (it->second != bytes) return name + " differs in content";
  }
  for (const auto& [name, bytes] : db)
    if (!da.count(name)) return name + " missing from " + a.string();
  return "";
}

std::uint64_t stored_state_hash(const fs::path& file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  h5::Id f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!f.valid()) throw std::runtime_error(file.string() + ": cannot open");
  h5::Id root(H5Gopen2(f, "/", H5P_DEFAULT));
  return h5::read_attr<std::uint64_t>(root, "state_hash");
}

std::string root_string_attr(const fs::path& file, const std::string& name) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  h5::Id f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!f.valid()) throw std::runtime_error(file.string() + ": cannot open");
  h5::Id root(H5Gopen2(f, "/", H5P_DEFAULT));
  return h5::read_string_attr(root, name);
}

}  // namespace gp::test
