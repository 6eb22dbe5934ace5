#pragma once

// Test helper: runs the `iac` program under test (IAC_PROGRAM, set by cli/CMakeLists.txt) as
// a child process, its stdout and stderr captured in files.

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace iac::testing {

/// What a finished `iac` process left.
struct IacOutput {
  int status = -1;  ///< the exit code; -1 if it did not exit normally (e.g. killed)
  int signal = 0;   ///< the signal that killed it, 0 if it exited
  std::string out, err;
};

/// A started `iac` process: `IacProcess(args, dir)` runs IAC_PROGRAM ARGS... with stdout and
/// stderr into dir/stdout.txt and dir/stderr.txt. Wait() reaps it; the destructor kills
/// (SIGKILL) and reaps it if nobody did, so no test leaves a process behind.
class IacProcess {
 public:
  IacProcess(const std::vector<std::string>& args, const std::filesystem::path& dir);
  ~IacProcess();
  IacProcess(const IacProcess&) = delete;
  IacProcess& operator=(const IacProcess&) = delete;

  /// True if the program started.
  bool started() const { return pid_ > 0; }
  /// Sends `signal` (e.g. SIGTERM, SIGKILL) to the process.
  void Signal(int signal) const;
  /// Waits for the process to end and returns its exit status and output.
  IacOutput Wait();

 private:
  pid_t pid_ = -1;
  std::filesystem::path out_path_, err_path_;
};

/// Runs `iac ARGS...` to its end (IacProcess(args, dir).Wait()).
IacOutput RunIac(const std::vector<std::string>& args, const std::filesystem::path& dir);

}  // namespace iac::testing
