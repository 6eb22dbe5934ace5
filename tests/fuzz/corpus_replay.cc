// The corpus replay: feeds files through a fuzz target's LLVMFuzzerTestOneInput, one at a
// time, in the normal build (no clang, no libFuzzer). ctest runs it on tests/corpus/NAME/
// (the seeds and every crash the fuzzer found), so a fixed crash stays fixed in every build,
// and under the sanitizer build (scripts/sanitize.sh) with ASan, UBSan and LSan.
//
//   fuzz_replay_NAME PATH...     files, or directories whose files are replayed (sorted)
//
// Prints each input before running it, so that a crash names its input, and after it whether
// it was accepted or rejected (with the message). Seeds (files named seed-*) must be
// accepted: a seed that is rejected fails the replay, so the seeds stay valid inputs as the
// readers change. Exit codes: 0 all inputs ran, 1 a seed was rejected, an input hung (more
// than IAC_REPLAY_TIMEOUT seconds, default 60) or a path could not be read, 77 the target is
// pending (ctest: skipped); a crash aborts.

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" const char* IacFuzzPending();

namespace {

namespace fs = std::filesystem;

char current_input[4096] = "";

extern "C" void OnAlarm(int) {
  const char prefix[] = "\nfuzz replay: HANG: the input ran out of time: ";
  [[maybe_unused]] ssize_t written = write(STDERR_FILENO, prefix, sizeof prefix - 1);
  written = write(STDERR_FILENO, current_input, std::strlen(current_input));
  written = write(STDERR_FILENO, "\n", 1);
  _exit(1);
}

}  // namespace

int main(int argc, char** argv) {
  if (const char* pending = IacFuzzPending()) {
    std::cout << "fuzz replay: skipped, the target is pending: " << pending << "\n";
    return 77;
  }
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    std::error_code error;
    if (fs::is_directory(argv[i], error)) {
      for (const fs::directory_entry& entry : fs::directory_iterator(argv[i])) {
        if (entry.is_regular_file()) inputs.push_back(entry.path());
      }
    } else if (fs::is_regular_file(argv[i], error)) {
      inputs.emplace_back(argv[i]);
    } else {
      std::cerr << "fuzz replay: no such file or directory: " << argv[i] << "\n";
      return 1;
    }
  }
  std::sort(inputs.begin(), inputs.end());
  const char* timeout_text = std::getenv("IAC_REPLAY_TIMEOUT");
  const unsigned timeout = timeout_text ? static_cast<unsigned>(std::atoi(timeout_text)) : 60;
  std::signal(SIGALRM, OnAlarm);
  int bad_seeds = 0;
  for (const fs::path& path : inputs) {
    std::ifstream file(path, std::ios::binary);
    if (!file) {
      std::cerr << "fuzz replay: cannot read " << path.string() << "\n";
      return 1;
    }
    std::ostringstream bytes;
    bytes << file.rdbuf();  // an empty file sets failbit on `bytes` only
    const std::string data = bytes.str();
    std::snprintf(current_input, sizeof current_input, "%s", path.c_str());
    std::cout << "fuzz replay: " << path.string() << " (" << data.size() << " bytes)" << std::endl;
    alarm(timeout);
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
    alarm(0);
    const std::string& rejection = iac::fuzz::LastRejection();
    std::cout << "  " << (rejection.empty() ? "accepted" : "rejected: " + rejection) << "\n";
    if (!rejection.empty() && path.filename().string().rfind("seed-", 0) == 0) {
      std::cout << "  FAIL: a seed must be a valid input\n";
      ++bad_seeds;
    }
  }
  std::cout << "fuzz replay: " << inputs.size() << " inputs, no crash";
  if (bad_seeds > 0) {
    std::cout << "; " << bad_seeds << " seeds rejected\n";
    return 1;
  }
  std::cout << "\n";
  return 0;
}
