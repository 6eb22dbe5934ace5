#include "diagrams/animation/mesh_library.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagrams/animation/animation_bodies.h"
#include "diagrams/animation/animation_json.h"
#include "plant/urdf/urdf_loader.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(MeshLibrary, Base64IsRfc4648) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

/// A package folder `pkg` with a.stl, sub/b.OBJ and c.dae, a URDF folder with its own
/// mesh, and a file beside them that no mesh may reach.
struct Folders {
  Folders() : root("mesh_library") {
    fs::create_directories(root.path() / "pkg" / "sub");
    fs::create_directories(root.path() / "urdf" / "meshes");
    Write("pkg/a.stl", "solid a\nendsolid a\n");
    Write("pkg/sub/b.OBJ", "v 0 0 0\n");
    Write("pkg/c.dae", "<COLLADA/>");
    Write("urdf/meshes/d.stl", "solid d\nendsolid d\n");
    Write("secret.stl", "not yours");
  }
  void Write(const std::string& name, const std::string& text) const {
    std::ofstream(root.path() / name, std::ios::binary) << text;
  }
  MeshFolders Of(bool allow_any_path = false) const {
    return MeshFolders{
        {{"pkg", (root.path() / "pkg").string()}}, (root.path() / "urdf").string(), allow_any_path};
  }
  testing::ScratchDir root;
};

TEST(MeshLibrary, ReadsPackageAndRelativeMeshesByFormat) {
  const Folders folders;
  MeshLibrary meshes(folders.Of());
  const auto a = meshes.Read("package://pkg/a.stl");
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->format, "stl");
  EXPECT_EQ(a->base64, Base64("solid a\nendsolid a\n"));
  EXPECT_EQ(meshes.Read("package://pkg/sub/b.OBJ")->format, "obj");
  EXPECT_EQ(meshes.Read("package://pkg/c.dae")->format, "dae");
  EXPECT_EQ(meshes.Read("meshes/d.stl")->base64, Base64("solid d\nendsolid d\n"));
  EXPECT_TRUE(meshes.warnings().empty());
}

TEST(MeshLibrary, AMeshItCannotGiveIsNoneWithAWarningNamingIt) {
  const Folders folders;
  MeshLibrary meshes(folders.Of());
  EXPECT_FALSE(meshes.Read("package://pkg/../secret.stl"));
  EXPECT_FALSE(meshes.Read("../secret.stl"));
  EXPECT_FALSE(meshes.Read((folders.root.path() / "secret.stl").string()));
  EXPECT_FALSE(meshes.Read("package://other/a.stl"));
  EXPECT_FALSE(meshes.Read("meshes/missing.stl"));
  EXPECT_FALSE(meshes.Read("package://pkg/a.ply"));
  ASSERT_EQ(meshes.warnings().size(), 6u);
  EXPECT_THAT(meshes.warnings()[0], HasSubstr("mesh 'package://pkg/../secret.stl' is outside its "
                                              "folder"));
  EXPECT_THAT(meshes.warnings()[1], HasSubstr("mesh '../secret.stl' is outside its folder"));
  EXPECT_THAT(meshes.warnings()[2], HasSubstr("is outside its folder"));
  EXPECT_THAT(meshes.warnings()[3],
              HasSubstr("mesh 'package://other/a.stl': no folder for package 'other' (give one "
                        "with --package-path other=DIR or robot.packages); drawn as a capsule"));
  EXPECT_THAT(meshes.warnings()[4], HasSubstr("mesh 'meshes/missing.stl': cannot read"));
  EXPECT_THAT(meshes.warnings()[5],
              HasSubstr("expected an STL, OBJ or Collada (.dae) file; drawn as a capsule"));
  // Asked again: the same answer, no second warning.
  EXPECT_FALSE(meshes.Read("package://other/a.stl"));
  EXPECT_EQ(meshes.warnings().size(), 6u);
  // --allow-any-path lifts the folder rule only.
  MeshLibrary any(folders.Of(true));
  EXPECT_EQ(any.Read("package://pkg/../secret.stl")->base64, Base64("not yours"));
}

TEST(MeshLibrary, MeshesPastTheBudgetAreLeftOut) {
  const Folders folders;
  MeshLibrary meshes(folders.Of(), Base64("solid a\nendsolid a\n").size());
  EXPECT_TRUE(meshes.Read("package://pkg/a.stl"));
  EXPECT_FALSE(meshes.Read("meshes/d.stl"));
  ASSERT_EQ(meshes.warnings().size(), 1u);
  EXPECT_THAT(meshes.warnings()[0], HasSubstr("would pass the page's budget"));
}

TEST(MeshLibrary, TheBodiesDrawTheMeshesItReadsAndCapsulesForTheRest) {
  const Folders folders;
  const std::string urdf = R"(<robot name="r">
  <link name="base"><inertial><mass value="10"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual><geometry><mesh filename="package://pkg/a.stl" scale="2 2 2"/></geometry></visual>
  </link>
  <link name="arm"><inertial><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual><geometry><mesh filename="package://gone/arm.stl"/></geometry></visual>
  </link>
  <joint name="j" type="continuous"><parent link="base"/><child link="arm"/>
    <origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>
</robot>)";
  const RobotModel robot = LoadUrdfString(urdf, "r.urdf");
  MeshLibrary meshes(folders.Of());
  const auto bodies = AnimationBodies::OfRobot(robot, &meshes);
  ASSERT_EQ(bodies[0].shapes.size(), 1u);
  EXPECT_EQ(bodies[0].shapes[0].kind, AnimationScene::ShapeKind::kMesh);
  EXPECT_EQ(bodies[0].shapes[0].mesh_format, "stl");
  EXPECT_EQ(bodies[0].shapes[0].size, (AnimationScene::Vec3{2, 2, 2}));
  EXPECT_EQ(bodies[1].shapes[0].kind, AnimationScene::ShapeKind::kCapsule);  // not found
  EXPECT_THAT(meshes.warnings(), ElementsAre(HasSubstr("package://gone/arm.stl")));
  // Without a library every mesh is a capsule (a base without visuals: a cube).
  EXPECT_EQ(AnimationBodies::OfRobot(robot)[0].shapes[0].kind, AnimationScene::ShapeKind::kBox);
  // The JSON carries the mesh's format and bytes.
  AnimationScene scene;
  scene.bodies = bodies;
  scene.frames.push_back({0.0, {{}, {}}, {true, true}, {0, 0, 0}, {0, 0, 0}, 0.0});
  const std::string json = AnimationJson::Write(scene, 30.0);
  EXPECT_THAT(json, HasSubstr("\"kind\":\"mesh\""));
  EXPECT_THAT(json, HasSubstr("\"format\":\"stl\",\"data\":\"" + bodies[0].shapes[0].mesh_base64));
}

TEST(MeshLibrary, ALinkWhoseVisualMeshIsOverTheBudgetIsDrawnWithItsCollisionGeometry) {
  // The arm's visual (big.dae) does not fit in the budget left by the base's a.stl; its
  // collision mesh (d.stl) and box do; the base's collision geometry is never drawn.
  const Folders folders;
  folders.Write("pkg/big.dae", "<COLLADA>" + std::string(200, ' ') + "</COLLADA>");
  const std::string urdf = R"(<robot name="r">
  <link name="base"><inertial><mass value="10"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual><geometry><mesh filename="package://pkg/a.stl"/></geometry></visual>
    <collision><geometry><box size="1 1 1"/></geometry></collision>
  </link>
  <link name="arm"><inertial><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual><geometry><mesh filename="package://pkg/big.dae"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/d.stl" scale="3 3 3"/></geometry></collision>
    <collision><origin xyz="0.5 0 0"/><geometry><box size="0.1 0.2 0.3"/></geometry></collision>
  </link>
  <joint name="j" type="continuous"><parent link="base"/><child link="arm"/>
    <origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>
</robot>)";
  const RobotModel robot = LoadUrdfString(urdf, "r.urdf");
  ASSERT_EQ(robot.bodies()[1].collisions.size(), 2u);
  EXPECT_EQ(robot.bodies()[1].collisions[0].link, "arm");
  const std::size_t budget = 2 * Base64("solid a\nendsolid a\n").size();  // a.stl and d.stl
  MeshLibrary meshes(folders.Of(), budget);
  const auto bodies = AnimationBodies::OfRobot(robot, &meshes);
  ASSERT_EQ(bodies[0].shapes.size(), 1u);
  EXPECT_EQ(bodies[0].shapes[0].mesh_format, "stl");
  ASSERT_EQ(bodies[1].shapes.size(), 2u);
  EXPECT_EQ(bodies[1].shapes[0].kind, AnimationScene::ShapeKind::kMesh);
  EXPECT_EQ(bodies[1].shapes[0].mesh_base64, Base64("solid d\nendsolid d\n"));
  EXPECT_EQ(bodies[1].shapes[0].size, (AnimationScene::Vec3{3, 3, 3}));
  EXPECT_EQ(bodies[1].shapes[1].kind, AnimationScene::ShapeKind::kBox);
  EXPECT_EQ(bodies[1].shapes[1].size, (AnimationScene::Vec3{0.1, 0.2, 0.3}));
  EXPECT_DOUBLE_EQ(bodies[1].shapes[1].offset.position[0], 0.5);
  EXPECT_THAT(meshes.warnings(),
              ElementsAre(AllOf(HasSubstr("mesh 'package://pkg/big.dae'"),
                                HasSubstr("would pass the page's budget"),
                                HasSubstr("drawn as link 'arm''s collision geometry"))));
}

}  // namespace
}  // namespace iac
