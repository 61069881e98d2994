// A program run as a child process (grainpulse itself, or mpirun around it),
// so tests can signal or kill it mid-sweep and read what it printed.
#pragma once

#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

namespace gp::test {

class Process {
 public:
  explicit Process(std::vector<std::string> argv);  // argv[0] is the program's path
  ~Process();                                       // kills it if still running
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int sig) const;
  int wait(double timeout_s = 120);  // exit code, or 128 + signal
  std::string out() const;
  std::string err() const;

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  std::filesystem::path out_path_, err_path_;
};

struct Result {
  int code;
  std::string out, err;
};
Result run_process(const std::vector<std::string>& argv, double timeout_s = 120);

// `grainpulse ARGS…` (GP_BINARY).
Result grainpulse(const std::vector<std::string>& args, double timeout_s = 120);

std::filesystem::path fresh_dir(const std::string& name);
std::string read_file(const std::filesystem::path& p);
void write_file(const std::filesystem::path& p, const std::string& text);

// The children of `parent` whose environment holds `assignment` (e.g. "OMPI_COMM_WORLD_RANK=1").
std::vector<pid_t> children_with_env(pid_t parent, const std::string& assignment);

}  // namespace gp::test
