#include "plant/mujoco/mujoco_mjcf.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plant/mujoco/mujoco_model.h"
#include "plant/urdf/urdf_loader.h"

namespace iac {
namespace {

using ::testing::HasSubstr;

RobotModel Paper() { return LoadUrdfFile(std::string(IAC_SOURCE_DIR) + "/robots/paper.urdf"); }

TEST(MujocoMjcf, PlanarBaseSlidesThenTurnsAndThePayloadIsAJointlessChild) {
  const std::string mjcf =
      WriteMujocoMjcf(Paper(), {Payload::PointMass("payload", "tool", 200.0)}, {});
  EXPECT_THAT(mjcf, HasSubstr("<compiler angle=\"radian\" inertiafromgeom=\"false\" "
                              "balanceinertia=\"false\" fusestatic=\"false\"/>\n"
                              "  <size njmax=\"0\" nconmax=\"0\" nstack=\"50000\"/>\n"));
  EXPECT_THAT(mjcf, HasSubstr("<body name=\"spacecraft\" pos=\"0 0 0\" quat=\"1 0 0 0\">\n"
                              "      <joint type=\"slide\" axis=\"1 0 0\" limited=\"false\"/>\n"
                              "      <joint type=\"slide\" axis=\"0 1 0\" limited=\"false\"/>\n"
                              "      <joint type=\"hinge\" axis=\"0 0 1\" limited=\"false\"/>\n"));
  EXPECT_THAT(mjcf, HasSubstr("<body name=\"payload\" pos=\"2 0 0\" quat=\"1 0 0 0\">\n"
                              "            <inertial pos=\"0 0 0\" quat=\"1 0 0 0\" mass=\"200\" "
                              "diaginertia=\"5e-07 5e-07 1e-06\"/>\n"
                              "          </body>"));
  EXPECT_EQ(MujocoModel(Paper(), {Payload::PointMass("payload", "tool", 200.0)}).mjcf(), mjcf);
}

TEST(MujocoMjcf, FreeBodiesGetAFreejointAndNamesAreEscaped) {
  Payload debris = Payload::PointMass("a<b>&\"c'", "tool", 3.0);
  const std::string mjcf = WriteMujocoMjcf(Paper(), {}, {debris});
  EXPECT_THAT(mjcf, HasSubstr("<body name=\"a&lt;b&gt;&amp;&quot;c&apos;\" pos=\"0 0 0\" "
                              "quat=\"1 0 0 0\">\n      <freejoint/>\n"));
  EXPECT_EQ(MujocoModel(Paper(), {}, {debris}).num_q(), 5 + 7);
}

TEST(MujocoMjcf, InvalidPayloadsAreNamed) {
  EXPECT_THAT([] { WriteMujocoMjcf(Paper(), {Payload::PointMass("p", "no_frame", 1.0)}, {}); },
              ::testing::ThrowsMessage<RobotModelError>(HasSubstr("no frame 'no_frame'")));
  EXPECT_THAT([] { WriteMujocoMjcf(Paper(), {}, {Payload::PointMass("rock", "tool", -1.0)}); },
              ::testing::ThrowsMessage<RobotModelError>(
                  HasSubstr("free body 'rock': mass_properties.mass must be > 0, got -1")));
}

}  // namespace
}  // namespace iac
