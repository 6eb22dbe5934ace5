#include "cli/gnuplot.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

#include "framework/data_folder.h"

extern char** environ;

namespace iac::cli {

namespace fs = std::filesystem;

int Spawn(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path PlotScriptDir() { return DataFolder("IAC_PLOT_DIR", "plot", "common.gp", IAC_PLOT_DIR); }

void RequireGnuplot(const fs::path& scripts) {
  if (!fs::exists(scripts / "common.gp")) {
    throw std::runtime_error("iac plot: no gnuplot scripts in '" + scripts.string() +
                             "' (set IAC_PLOT_DIR to the folder holding common.gp)");
  }
  if (Spawn({"gnuplot", "-e", "set terminal pngcairo; set terminal svg"}) != 0) {
    throw std::runtime_error(
        "iac plot: needs gnuplot with the pngcairo and svg terminals (Debian: gnuplot-nox); "
        "check with `gnuplot -e \"set terminal\"`");
  }
}

std::string GnuplotString(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += (c == '\'') ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace iac::cli
