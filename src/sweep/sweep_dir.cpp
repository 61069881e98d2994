#include "sweep/sweep_dir.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <fmt/format.h>

#include "sinks/atomic_file.hpp"
#include "sweep/toml_lines.hpp"

namespace gp::sweep {

namespace fs = std::filesystem;

namespace {

std::optional<std::string> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// "DIR/.name.<host>.<pid>.tmp": no other process writes the same temporary.
fs::path private_temp(const fs::path& path) {
  char host[256] = "host";
  ::gethostname(host, sizeof host - 1);
  return path.parent_path() / fmt::format(".{}.{}.{}.tmp", path.filename().string(), host, ::getpid());
}

void write_fully(const fs::path& tmp, const std::string& content) {
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("{}: cannot write: {}", tmp.string(), std::strerror(errno)));
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error(fmt::format("{}: write failed: {}", tmp.string(), std::strerror(err)));
    }
    p += n, left -= std::size_t(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error(fmt::format("{}: write failed: {}", tmp.string(), std::strerror(err)));
  }
}

// The first significant line (comments and blank lines aside) where two sweep files differ.
std::string first_difference(const std::string& ours_name, const std::string& ours, const std::string& theirs_name,
                             const std::string& theirs) {
  auto significant = [](const std::string& text) {
    std::vector<std::pair<std::size_t, std::string>> out;
    const auto lines = scan_toml_lines(text);
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (!lines[i].significant.empty()) out.emplace_back(i + 1, lines[i].significant);
    return out;
  };
  const auto a = significant(ours), b = significant(theirs);
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    if (i < a.size() && i < b.size() && a[i].second == b[i].second) continue;
    auto show = [](const std::string& name, const auto& v, std::size_t k) {
      return k < v.size() ? fmt::format("{}:{} reads `{}`", name, v[k].first, v[k].second) : fmt::format("{} ends", name);
    };
    return show(theirs_name, b, i) + " but " + show(ours_name, a, i);
  }
  return "";
}

// Only what a sweep starting in DIR writes before its sweep.toml (another shard may be starting now).
bool only_sweep_files(const fs::path& root) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(root, ec)) {
    const std::string name = e.path().filename().string();
    const bool temp = name.size() > 5 && name.front() == '.' && name.ends_with(".tmp");
    if (name != "base_scene.toml" && name != ".sweep.lock" && name != "shards" && !temp) return false;
  }
  return true;
}

}  // namespace

void write_shared_file(const fs::path& path, const std::string& content) {
  const fs::path tmp = private_temp(path);
  write_fully(tmp, content);
  commit_temp(tmp, path);
}

SweepLock& SweepLock::operator=(SweepLock&& o) noexcept {
  if (this != &o) {
    for (int fd : fds_) ::close(fd);
    fds_ = std::move(o.fds_);
    o.fds_.clear();
  }
  return *this;
}

SweepLock::~SweepLock() {
  for (int fd : fds_) ::close(fd);
}

SweepLock SweepLock::acquire(const SweepDir& dir, int shard, int shards) {
  SweepLock lock;
  auto take = [&](const fs::path& path, int how, const std::string& holder) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error(fmt::format("{}: cannot create: {}", path.string(), std::strerror(errno)));
    if (::flock(fd, how | LOCK_NB) != 0) {
      ::close(fd);
      throw SweepDirError(fmt::format("{}: {} is running in it now; wait for it to finish, or use another --out",
                                      dir.root.string(), holder));
    }
    lock.fds_.push_back(fd);
  };
  // The whole sweep and --merge hold the folder's lock exclusively; shards share it and each holds its own.
  const fs::path folder = dir.root / ".sweep.lock";
  if (shard < 0) {
    take(folder, LOCK_EX, "another grainpulse sweep (or a shard of it)");
  } else {
    take(folder, LOCK_SH, "a whole-sweep grainpulse sweep or --merge");
    ensure_writable_dir(dir.root / "shards");
    take(dir.root / "shards" / fmt::format(".shard-{}-of-{}.lock", shard, shards), LOCK_EX,
         fmt::format("another grainpulse sweep of shard {} of {}", shard, shards));
  }
  return lock;
}

SweepLock prepare_sweep_dir(const SweepDir& dir, const SweepFile& sweep, int shard, int shards) {
  std::error_code ec;
  // Refused before anything is written into someone else's folder.
  if (fs::exists(dir.root, ec) && !fs::exists(dir.manifest(), ec) && !only_sweep_files(dir.root))
    throw SweepDirError(fmt::format("{}: not a sweep folder (it is not empty and holds no sweep.toml); give --out a new "
                                    "or empty folder",
                                    dir.root.string()));
  ensure_writable_dir(dir.root);
  SweepLock lock = SweepLock::acquire(dir, shard, shards);
  if (!fs::exists(dir.manifest(), ec)) {
    // The scene every run reads goes in first: a process that finds sweep.toml finds it too.
    write_shared_file(dir.base_scene(), sweep.scene_text);
    const fs::path tmp = private_temp(dir.manifest());
    write_fully(tmp, sweep.text);
    const int rc = ::link(tmp.c_str(), dir.manifest().c_str());  // exclusive: fails if another shard made it first
    const int err = errno;
    ::unlink(tmp.c_str());
    if (rc != 0 && err != EEXIST)
      throw std::runtime_error(fmt::format("{}: cannot create: {}", dir.manifest().string(), std::strerror(err)));
    if (rc == 0) return lock;
  }
  const auto stored = slurp(dir.manifest());
  if (!stored) throw std::runtime_error(fmt::format("{}: cannot read: {}", dir.manifest().string(), std::strerror(errno)));
  const SweepFile ours = [&] {
    SweepFile s;
    s.text = *stored;
    for (const auto& l : scan_toml_lines(*stored))
      if (!l.significant.empty()) s.signature += l.significant + "\n";
    return s;
  }();
  if (ours.signature != sweep.signature)
    throw SweepDirError(fmt::format("{}: made from a different sweep file ({}): {}; rerun this sweep in a new --out folder, "
                                    "or run the sweep file that made it",
                                    dir.root.string(), dir.manifest().string(),
                                    first_difference(dir.manifest().string(), *stored, sweep.path, sweep.text)));
  // Same sweep (comments may differ): make sure the runs' scene file is there and current.
  const auto base = slurp(dir.base_scene());
  if (!base || *base != sweep.scene_text) write_shared_file(dir.base_scene(), sweep.scene_text);
  return lock;
}

std::string read_manifest(const SweepDir& dir) {
  const auto text = slurp(dir.manifest());
  if (!text)
    throw SweepDirError(fmt::format("{}: not a sweep folder (no readable sweep.toml: {})", dir.root.string(), std::strerror(errno)));
  return *text;
}

std::optional<SweepRow> finished_row(const SweepDir& dir, const SweepPoint& p, bool failed_too) {
  const fs::path rd = dir.run_dir(p);
  const auto scene = slurp(rd / "scene.toml");
  if (!scene || *scene != p.scene_toml) return std::nullopt;
  const auto text = slurp(rd / "summary.json");
  if (!text) return std::nullopt;
  try {
    const auto summary = nlohmann::json::parse(*text);
    SweepRow row = row_from_summary(p, summary);
    if (row.status == "completed" || (failed_too && row.status == "failed")) return row;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

void start_run_dir(const SweepDir& dir, const SweepPoint& p) {
  const fs::path rd = dir.run_dir(p);
  ensure_writable_dir(rd);
  std::error_code ec;
  for (const char* stale : {"summary.json", "run.h5", "error.txt", ".checkpoint.h5"}) fs::remove(rd / stale, ec);
  write_file_atomically(rd / "scene.toml", p.scene_toml);
}

}  // namespace gp::sweep
