#include "quick_figures.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace gp::test {

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

QuickFigures run_or_reuse() {
  QuickFigures q;
  q.dir = GP_FIGURES_QUICK_DIR;
  fs::create_directories(q.dir.parent_path());
  const std::string lock = q.dir.string() + ".lock";
  const int fd = ::open(lock.c_str(), O_CREAT | O_RDWR, 0644);
  if (fd >= 0) ::flock(fd, LOCK_EX);
  const fs::path bin = GP_BINARY;
  const std::string stamp = std::to_string(fs::file_size(bin)) + " " + std::to_string(fs::last_write_time(bin).time_since_epoch().count());
  const bool fresh = fs::exists(q.dir / "stamp") && slurp(q.dir / "stamp") == stamp && fs::exists(q.dir / "rc");
  if (!fresh) {
    fs::remove_all(q.dir);
    const int status = std::system((bin.string() + " figures --quick --quiet --out " + q.dir.string()).c_str());
    q.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ofstream(q.dir / "rc") << q.rc;
    std::ofstream(q.dir / "stamp") << stamp;
  } else {
    q.rc = std::stoi(slurp(q.dir / "rc"));
  }
  if (fd >= 0) ::flock(fd, LOCK_UN), ::close(fd);
  if (fs::exists(q.dir / "figures.json")) {
    std::ifstream in(q.dir / "figures.json");
    q.j = nlohmann::json::parse(in);
  }
  return q;
}

}  // namespace

const QuickFigures& quick_figures() {
  static const QuickFigures q = run_or_reuse();
  return q;
}

}  // namespace gp::test
