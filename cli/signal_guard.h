#pragma once

#include <atomic>
#include <csignal>

namespace iac::cli {

/// Turns SIGINT and SIGTERM into a flag while it lives, so that runs stop at their next step
/// with their files written (RunOptions::interrupt) instead of dying. One at a time.
class SignalGuard {
 public:
  /// Clears the flag and installs the handler.
  SignalGuard();
  /// Restores the handlers that were there before.
  ~SignalGuard();
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

  /// Set by the first SIGINT or SIGTERM since construction.
  static const std::atomic<bool>& interrupt();
  /// That signal's number, 0 if none came: the exit code is 128 + it (130, 143).
  static int signal_number();

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace iac::cli
