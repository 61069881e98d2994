// Bitwise comparison of the datasets of two HDF5 files, for the determinism
// and resume tests: "bit-identical datasets in run.h5".
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gp::test {

// Every dataset under the given groups (e.g. "/observables"), as raw bytes in
// the file's own type. Throws if the file cannot be read.
std::map<std::string, std::vector<unsigned char>> read_datasets(const std::filesystem::path& file,
                                                               const std::vector<std::string>& groups);

// "" when equal; otherwise a description of the first difference.
std::string compare_datasets(const std::filesystem::path& a, const std::filesystem::path& b,
                             const std::vector<std::string>& groups = {"/observables", "/particles"});

// Root attribute state_hash (FNV-1a of the final state's bits).
std::uint64_t stored_state_hash(const std::filesystem::path& file);

// A root string attribute (status, ...).
std::string root_string_attr(const std::filesystem::path& file, const std::string& name);

}  // namespace gp::test
