#pragma once

#include <ostream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagrams/yaml/input_error.h"

namespace iac::testing {

/// One malformed file of a reader's table test, read as "test.yaml": its text, and where and
/// what the InputError must say.
struct MalformedYaml {
  std::string name;
  std::string text;
  int line, column;
  std::string key_path;
  std::string message;  ///< a part of the message
};

inline void PrintTo(const MalformedYaml& m, std::ostream* out) { *out << m.name; }

/// Expects `e` at test.yaml, m's line, column and key path, with m's message in it.
inline void ExpectErrorAsListed(const InputError& e, const MalformedYaml& m) {
  EXPECT_EQ(e.file(), "test.yaml") << e.what();
  EXPECT_EQ(e.line(), m.line) << e.what();
  EXPECT_EQ(e.column(), m.column) << e.what();
  EXPECT_EQ(e.key_path(), m.key_path) << e.what();
  EXPECT_THAT(e.message(), ::testing::HasSubstr(m.message));
}

}  // namespace iac::testing
