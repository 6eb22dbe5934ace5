#pragma once

// The frame of a fuzz target: one file tests/fuzz/NAME_fuzz.cc is one target (see
// tests/fuzz/README.md). The file writes its body with IAC_FUZZ_TARGET and names the
// exception types with which it may reject an input:
//
//   #include "plant/model/robot_model_error.h"
//   #include "plant/urdf/urdf_loader.h"
//   #include "tests/fuzz/fuzz_target.h"
//
//   IAC_FUZZ_TARGET(text, iac::RobotModelError) { iac::LoadUrdfString(text, "fuzz.urdf"); }
//
// The body gets the input as a std::string (any bytes). An exception of a listed type is a
// rejected input: fine. Any other exception aborts with its type and message, which libFuzzer
// (and the corpus replay, tests/fuzz/corpus_replay.cc) reports as a crash; so do crashes,
// sanitizer reports and leaks.
//
// A target whose entry point does not exist yet is written with IAC_FUZZ_PENDING("why")
// instead: it compiles, its corpus replay test is skipped and scripts/fuzz.sh skips it.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

namespace iac::fuzz {

/// Prints what escaped a target and aborts (libFuzzer saves the input as a crash).
[[noreturn]] inline void Unexpected(const char* kind, const char* type, const char* what) {
  std::fprintf(stderr, "fuzz target: the input was rejected with %s %s: %s\n", kind, type, what);
  std::fflush(stderr);
  std::abort();
}

/// Reports a broken property of an accepted input (e.g. a round trip that changes it) and
/// aborts, so that libFuzzer saves the input as a crash.
[[noreturn]] inline void Finding(const std::string& message) {
  std::fprintf(stderr, "fuzz target: %s\n", message.c_str());
  std::fflush(stderr);
  std::abort();
}

/// Whether `e` is of one of the types `Allowed...` (or of a type derived from one).
template <typename... Allowed>
struct Accepts;
template <>
struct Accepts<> {
  static bool Is(const std::exception&) { return false; }
};
template <typename First, typename... Rest>
struct Accepts<First, Rest...> {
  static bool Is(const std::exception& e) {
    return dynamic_cast<const First*>(&e) != nullptr || Accepts<Rest...>::Is(e);
  }
};

/// The message of the last input's rejection; empty if it was accepted (for the replay).
inline std::string& LastRejection() {
  static std::string message;
  return message;
}

/// Runs `body`: 0 when it returns or throws one of `Allowed...`; aborts otherwise.
template <typename... Allowed>
int RunTarget(void (*body)(const std::string&), const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  LastRejection().clear();
  try {
    body(text);
  } catch (const std::exception& e) {
    if (!Accepts<Allowed...>::Is(e)) {
      Unexpected("the unexpected exception type", typeid(e).name(), e.what());
    }
    LastRejection() = e.what();
  } catch (...) {
    Unexpected("an exception", "not derived from std::exception", "(no message)");
  }
  return 0;
}

}  // namespace iac::fuzz

/// Defines the target's body `void (const std::string& TEXT)`; the rest of the arguments
/// are the exception types that reject an input.
#define IAC_FUZZ_TARGET(TEXT, ...)                                                    \
  static void IacFuzzBody(const std::string& TEXT);                                   \
  extern "C" const char* IacFuzzPending() { return nullptr; }                         \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    return ::iac::fuzz::RunTarget<__VA_ARGS__>(&IacFuzzBody, data, size);             \
  }                                                                                   \
  static void IacFuzzBody(const std::string& TEXT)

/// A target that waits for its entry point: it compiles and does nothing; its replay test
/// is skipped (exit 77), scripts/fuzz.sh skips it (it looks for IAC_FUZZ_PENDING in the
/// source), and the libFuzzer program, run by hand, says so and exits.
#define IAC_FUZZ_PENDING(REASON)                                                \
  extern "C" const char* IacFuzzPending() { return REASON; }                    \
  extern "C" int LLVMFuzzerInitialize(int*, char***) {                          \
    std::fprintf(stderr, "fuzz target pending, nothing to fuzz: %s\n", REASON); \
    std::exit(0);                                                               \
  }                                                                             \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
