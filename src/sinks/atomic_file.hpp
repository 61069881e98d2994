// Outputs are written under a temporary name and renamed into place when
// complete, so an interrupted or failed run never leaves a half-written file.
#pragma once

#include <filesystem>
#include <string>

namespace gp {

// Writes content to path atomically (path.tmp → fsync → rename). Throws std::runtime_error naming the path.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

// The temporary sibling used while a file is being written: "dir/.name.tmp".
std::filesystem::path temp_path_for(const std::filesystem::path& final_path);

// Renames tmp onto final (same directory, atomic on POSIX). Throws naming both.
void commit_temp(const std::filesystem::path& tmp, const std::filesystem::path& final_path);

// Creates dir (and parents) and checks it is writable; throws with the reason.
void ensure_writable_dir(const std::filesystem::path& dir);

}  // namespace gp
