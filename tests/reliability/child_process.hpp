// Runs the real grainpulse binary as a child process, so tests can send it
// signals, limit its file size, or run it as an unprivileged user.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <sys/types.h>
#include <utility>
#include <vector>

namespace gp::test {

struct ChildOptions {
  ChildOptions(std::vector<std::string> a) : args(std::move(a)) {}  // NOLINT: implicit on purpose
  std::vector<std::string> args;                 // after the program name
  std::optional<uid_t> uid;                      // run as this user (tests running as root)
  std::optional<unsigned long long> file_limit;  // RLIMIT_FSIZE in bytes ("disk full" at that size)
};

class Child {
 public:
  explicit Child(const ChildOptions& opt);  // starts GP_BINARY; stdout/stderr go to temporary files
  ~Child();                                 // kills the child if still running
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int sig) const;
  // Waits up to timeout_s; returns the exit code, or 128 + signal if killed by one.
  int wait(double timeout_s = 300);
  std::string err() const;  // everything the child wrote to stderr
  std::string out() const;

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  std::filesystem::path out_path_, err_path_;
};

// Runs to completion: {exit code, stderr}.
struct Finished {
  int code;
  std::string err;
};
Finished run_child(const ChildOptions& opt, double timeout_s = 300);

// Waits until path exists (true) or timeout_s passes (false).
bool wait_for_file(const std::filesystem::path& path, double timeout_s);

// A fresh, empty folder under the system temp dir.
std::filesystem::path fresh_dir(const std::string& name);

}  // namespace gp::test
