#include "tests/cli/iac_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include "tests/file_text.h"

extern char** environ;

namespace iac::testing {

IacProcess::IacProcess(const std::vector<std::string>& args, const std::filesystem::path& dir)
    : out_path_(dir / "stdout.txt"), err_path_(dir / "stderr.txt") {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> argv_strings{IAC_PROGRAM};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& arg : argv_strings) argv.push_back(arg.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) == 0) pid_ = pid;
  posix_spawn_file_actions_destroy(&actions);
}

IacProcess::~IacProcess() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

void IacProcess::Signal(int signal) const {
  if (pid_ > 0) kill(pid_, signal);
}

IacOutput IacProcess::Wait() {
  IacOutput output;
  if (pid_ <= 0) return output;
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  output.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  output.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  output.out = FileText(out_path_);
  output.err = FileText(err_path_);
  return output;
}

IacOutput RunIac(const std::vector<std::string>& args, const std::filesystem::path& dir) {
  return IacProcess(args, dir).Wait();
}

}  // namespace iac::testing
