#include "sinks/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <unistd.h>

#include <fmt/format.h>

namespace gp {

namespace fs = std::filesystem;

fs::path temp_path_for(const fs::path& final_path) {
  return final_path.parent_path() / ("." + final_path.filename().string() + ".tmp");
}

void commit_temp(const fs::path& tmp, const fs::path& final_path) {
  if (std::rename(tmp.c_str(), final_path.c_str()) != 0)
    throw std::runtime_error(fmt::format("{}: cannot move into place from {}: {}", final_path.string(), tmp.string(),
                                         std::strerror(errno)));
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  const fs::path tmp = temp_path_for(path);
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("{}: cannot write: {}", path.string(), std::strerror(errno)));
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error(fmt::format("{}: write failed: {}", path.string(), std::strerror(err)));
    }
    p += n;
    left -= std::size_t(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    int err = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error(fmt::format("{}: write failed: {}", path.string(), std::strerror(err)));
  }
  commit_temp(tmp, path);
}

void ensure_writable_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot create output folder: {}", dir.string(), ec.message()));
  if (::access(dir.c_str(), W_OK) != 0)
    throw std::runtime_error(fmt::format("{}: output folder is not writable: {}", dir.string(), std::strerror(errno)));
}

}  // namespace gp
