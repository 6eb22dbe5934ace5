#include "diagrams/yaml/input_error.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(InputErrorTest, FormatsPositionAndKeyPath) {
  const InputError e("scenario.yaml", 3, 5, "controller.gains.kp[1]", "expected a number, got 'x'");
  EXPECT_STREQ(e.what(), "scenario.yaml:3:5: controller.gains.kp[1]: expected a number, got 'x'");
  EXPECT_EQ(e.file(), "scenario.yaml");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 5);
  EXPECT_EQ(e.key_path(), "controller.gains.kp[1]");
  EXPECT_EQ(e.message(), "expected a number, got 'x'");
}

TEST(InputErrorTest, LeavesOutWhatIsNotKnown) {
  EXPECT_STREQ(InputError("s.yaml", 1, 1, "", "expected a map").what(),
               "s.yaml:1:1: expected a map");
  EXPECT_STREQ(InputError("--set", 0, 0, "payloads[0].mass", "expected a number").what(),
               "--set payloads[0].mass: expected a number");
  EXPECT_STREQ(InputError("s.yaml", 0, 0, "", "cannot open the file").what(),
               "s.yaml: cannot open the file");
}

TEST(InputErrorTest, IsAnInvalidArgument) {
  EXPECT_THROW(throw InputError("f", 1, 2, "a", "b"), std::invalid_argument);
}

}  // namespace
}  // namespace iac
