#include "cli/signal_guard.h"

namespace iac::cli {

namespace {

std::atomic<bool> g_interrupt{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void OnSignal(int signal) {
  g_signal = signal;
  g_interrupt.store(true);
}

}  // namespace

SignalGuard::SignalGuard() {
  g_interrupt.store(false);
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &old_int_);
  sigaction(SIGTERM, &action, &old_term_);
}

SignalGuard::~SignalGuard() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

const std::atomic<bool>& SignalGuard::interrupt() { return g_interrupt; }

int SignalGuard::signal_number() { return g_signal; }

}  // namespace iac::cli
