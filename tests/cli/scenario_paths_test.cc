// What files a scenario can make `iac` read (README.md, "Security"): its robot.urdf is
// resolved relative to the scenario file's folder and must stay inside it, symbolic links
// resolved, unless --allow-any-path; a URDF's mesh file names are kept as names and never
// opened. Each case runs `iac show FILE.yaml` (it reads the scenario and its robot).

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/cli/iac_process.h"
#include "tests/file_text.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::IacOutput;

const testing::ScratchDir& PathsScratch() {
  static const testing::ScratchDir dir("scenario_paths_test");
  return dir;
}

void Write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

/// The paper's arm (robots/paper.urdf) with a mesh visual on its first link, whose file
/// `mesh` need not exist.
std::string ArmWithMesh(const std::string& mesh) {
  std::string urdf = testing::FileText(IAC_SOURCE_DIR "/robots/paper.urdf");
  const std::string box = R"(<geometry><box size="2 0.1 0.1"/></geometry>)";
  const std::size_t at = urdf.find(box);
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos) {
    urdf.replace(at, box.size(), "<geometry><mesh filename=\"" + mesh + "\"/></geometry>");
  }
  return urdf;
}

/// A scenario of the robot `urdf` (as written in the file), in `folder`.
fs::path ScenarioIn(const fs::path& folder, const std::string& urdf) {
  const fs::path path = folder / "scenario.yaml";
  Write(path, "robot:\n  urdf: " + urdf +
                  "\npath:\n  start: [1.5, 1.7320508075688772]\n  segments:\n"
                  "    - line: {to: [1.6, 1.8], duration: 1}\n");
  return path;
}

IacOutput Show(const fs::path& scenario, const std::vector<std::string>& more = {}) {
  std::vector<std::string> args{"show", scenario.string()};
  args.insert(args.end(), more.begin(), more.end());
  return testing::RunIac(args, PathsScratch().path());
}

void ExpectOutside(const IacOutput& output, const std::string& urdf) {
  EXPECT_EQ(output.status, 2) << output.err;
  EXPECT_THAT(output.err, HasSubstr("robot.urdf: '" + urdf + "' is outside the scenario's folder"));
  EXPECT_THAT(output.err, HasSubstr("--allow-any-path"));
}

TEST(ScenarioPaths, ARobotInTheScenariosFolderOrBelowIsRead) {
  const fs::path root = PathsScratch().path() / "below";
  Write(root / "robots" / "arm.urdf", ArmWithMesh("meshes/link1.stl"));
  const IacOutput output = Show(ScenarioIn(root, "robots/arm.urdf"));
  EXPECT_EQ(output.status, 0) << output.err;
  EXPECT_THAT(output.out, HasSubstr("urdf: robots/arm.urdf"));
}

TEST(ScenarioPaths, ARobotAboveTheFolderIsRefusedUnlessAllowed) {
  const fs::path root = PathsScratch().path() / "above";
  Write(root / "arm.urdf", ArmWithMesh("link1.stl"));
  const fs::path scenario = ScenarioIn(root / "mine", "../arm.urdf");
  ExpectOutside(Show(scenario), "../arm.urdf");
  EXPECT_EQ(Show(scenario, {"--allow-any-path"}).status, 0);
}

TEST(ScenarioPaths, AnAbsolutePathIsRefusedEvenInsideTheFolder) {
  const fs::path root = PathsScratch().path() / "absolute";
  Write(root / "arm.urdf", ArmWithMesh("link1.stl"));
  const std::string absolute = fs::absolute(root / "arm.urdf").string();
  ExpectOutside(Show(ScenarioIn(root, absolute)), absolute);
  EXPECT_EQ(Show(ScenarioIn(root, absolute), {"--allow-any-path"}).status, 0);
}

TEST(ScenarioPaths, ASymbolicLinkOutOfTheFolderIsRefused) {
  const fs::path root = PathsScratch().path() / "link";
  Write(root / "elsewhere" / "arm.urdf", ArmWithMesh("link1.stl"));
  fs::create_directories(root / "mine");
  fs::create_symlink(fs::absolute(root / "elsewhere" / "arm.urdf"), root / "mine" / "arm.urdf");
  ExpectOutside(Show(ScenarioIn(root / "mine", "arm.urdf")), "arm.urdf");
}

TEST(ScenarioPaths, MeshFilesAreNamesNeverOpened) {
  // Files that do not exist, one outside every folder, one a URL: the URDF loads all the same.
  const fs::path root = PathsScratch().path() / "meshes";
  for (const std::string mesh : {"/nonexistent/secret.stl", "package://arm/meshes/link1.dae",
                                 "https://example.invalid/link1.stl", "../../../etc/shadow"}) {
    SCOPED_TRACE(mesh);
    Write(root / "arm.urdf", ArmWithMesh(mesh));
    const IacOutput output = Show(ScenarioIn(root, "arm.urdf"));
    EXPECT_EQ(output.status, 0) << output.err;
    const IacOutput robot = testing::RunIac({"robot", (root / "arm.urdf").string()}, root);
    EXPECT_EQ(robot.status, 0) << robot.err;
  }
}

TEST(ScenarioPaths, ARunKeepsItsRobotSoItsResultsFolderAnimatesAlone) {
  // The scenario names its robot by a path relative to its own folder; the results folder is
  // elsewhere. The run keeps a copy (NAME.urdf), which `iac animate` reads from the results
  // folder alone, even after the original is gone.
  const fs::path root = PathsScratch().path() / "kept";
  Write(root / "robots" / "arm.urdf", ArmWithMesh("meshes/link1.stl"));
  const fs::path scenario = ScenarioIn(root, "robots/arm.urdf");
  const fs::path out = PathsScratch().path() / "kept-results";
  const IacOutput run = testing::RunIac({"run", scenario.string(), "--out", out.string()}, root);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(testing::FileText((out / "scenario.urdf").string()),
            testing::FileText((root / "robots" / "arm.urdf").string()));
  EXPECT_THAT(testing::FileText((out / "scenario.scenario.yaml").string()),
              HasSubstr("urdf: scenario.urdf\n"));
  fs::remove_all(root);
  const IacOutput animate =
      testing::RunIac({"animate", (out / "scenario.csv").string()}, PathsScratch().path());
  EXPECT_EQ(animate.status, 0) << animate.err;
  EXPECT_TRUE(fs::exists(out / "scenario.html"));
  EXPECT_EQ(Show(out / "scenario.scenario.yaml").status, 0);
}

}  // namespace
}  // namespace iac
