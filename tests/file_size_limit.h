#pragma once

// Test helper: makes writes past a file size fail with EFBIG ("File too large"), the way a
// full disk fails them, so that I/O error paths can be tested without filling a disk.

#include <signal.h>
#include <sys/resource.h>

namespace iac::testing {

/// While alive, this process cannot write a file past `bytes` (RLIMIT_FSIZE; SIGXFSZ is
/// ignored so write(2) returns EFBIG instead of killing the process). Restores both.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    old_handler_ = ::signal(SIGXFSZ, SIG_IGN);
    ::getrlimit(RLIMIT_FSIZE, &old_limit_);
    rlimit limit = old_limit_;
    limit.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_limit_);
    ::signal(SIGXFSZ, old_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit old_limit_;
  sighandler_t old_handler_;
};

}  // namespace iac::testing
