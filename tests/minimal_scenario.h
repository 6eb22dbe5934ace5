#pragma once

namespace iac::testing {

/// The smallest scenario the reader accepts: the paper's arm on a one-segment path (the
/// same file as tests/corpus/scenario/seed-minimal.yaml).
inline constexpr const char* kMinimalScenario = R"(robot:
  urdf: paper
path:
  start: [1.5, 1.7320508075688772]
  segments:
    - line: {to: [1.6, 1.8], duration: 1}
)";

}  // namespace iac::testing
