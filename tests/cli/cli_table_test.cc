// Table-driven tests of the `iac` program on malformed input files: each case is an edit of a
// valid base file, written to disk and given to the program, which must exit 2 with a
// message that names the file, the position and the field.
//
//   URDF: `iac robot FILE.urdf` (plant/urdf_loader.h's messages: FILE:LINE: link|joint
//   'NAME': FIELD ...).
//   Scenario YAML: `iac run FILE.yaml` does not exist yet; ScenarioFileTable below is the
//   hook (see its comment).

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/scratch_dir.h"

extern char** environ;

namespace iac {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

struct Output {
  int status = -1;  // the exit code, -1 if the program did not exit normally
  std::string out, err;
};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const testing::ScratchDir& Scratch() {
  static const testing::ScratchDir dir("cli_table_test");
  return dir;
}

/// Runs the iac program (IAC_PROGRAM) with `args`, stdout and stderr into files.
Output RunIac(const std::vector<std::string>& args) {
  const std::string out_path = (Scratch().path() / "stdout.txt").string();
  const std::string err_path = (Scratch().path() / "stderr.txt").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> argv_strings{IAC_PROGRAM};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& arg : argv_strings) argv.push_back(arg.data());
  argv.push_back(nullptr);
  Output output;
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    ADD_FAILURE() << "cannot start " << IAC_PROGRAM;
    return output;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  output.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  output.out = ReadFile(out_path);
  output.err = ReadFile(err_path);
  return output;
}

/// `text` with its one occurrence of `from` replaced by `to`; a failure if `from` is not
/// found exactly once (the table would test nothing, or something else).
std::string EditedOnce(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos) {
    ADD_FAILURE() << "the base file must contain '" << from << "' exactly once";
    return text;
  }
  return text.substr(0, at) + to + text.substr(at + from.size());
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = (Scratch().path() / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// One malformed file: the base with `from` replaced by `to`. The program must exit 2 and
/// print `error: FILE:POSITION: WHERE` and then a message containing `field` and every one
/// of `words`. URDF: POSITION is the line, WHERE "link 'NAME': ", "joint 'NAME': ", or ""
/// for the document; scenario YAML: POSITION is LINE:COLUMN, WHERE "KEY.PATH: ".
struct BadFile {
  std::string name;
  std::string from, to;
  std::string position;
  std::string where;
  std::string field;
  std::vector<std::string> words;
};

/// Runs `iac COMMAND... FILE` on every case, FILE = the case written as NAME.EXTENSION, and
/// checks the exit code (2) and the message. The base itself must be accepted (exit 0).
void ExpectEveryFileRejected(const std::vector<std::string>& command, const std::string& base,
                             const std::string& extension, const std::vector<BadFile>& cases) {
  std::vector<std::string> args = command;
  args.push_back(WriteFile("base." + extension, base));
  const Output accepted = RunIac(args);
  ASSERT_EQ(accepted.status, 0) << "the base file is rejected: " << accepted.err;
  for (const BadFile& bad : cases) {
    SCOPED_TRACE(bad.name);
    const std::string path = WriteFile(bad.name + "." + extension, EditedOnce(base, bad.from, bad.to));
    args.back() = path;
    const Output output = RunIac(args);
    EXPECT_EQ(output.status, 2) << output.err;
    EXPECT_THAT(output.err, StartsWith("error: " + path + ":" + bad.position + ": " + bad.where))
        << bad.name;
    EXPECT_THAT(output.err, HasSubstr(bad.field)) << bad.name;
    for (const std::string& word : bad.words) EXPECT_THAT(output.err, HasSubstr(word)) << bad.name;
    EXPECT_EQ(output.out, "") << bad.name;
  }
}

// ---- URDF through `iac robot FILE.urdf` ---------------------------------------------------

// A valid free-floating arm: revolute, prismatic and continuous joints, a fixed tool, visuals
// with a material. Line numbers are on the right; the table's lines refer to them.
const char kBaseUrdf[] =
    R"(<?xml version="1.0"?>
<robot name="table">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="world"/>
  <joint name="base_joint" type="floating">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="100"/>
      <inertia ixx="10" ixy="0" ixz="0" iyy="10" iyz="0" izz="10"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><box size="1 1 1"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper_arm"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="50" velocity="1"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.5 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="0.4"/>
    </inertial>
    <visual>
      <origin xyz="0.5 0 0"/>
      <geometry><cylinder radius="0.05" length="1"/></geometry>
    </visual>
  </link>
  <joint name="elbow" type="prismatic">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="1 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.5" effort="100" velocity="0.2"/>
  </joint>
  <link name="forearm">
    <inertial>
      <mass value="2"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <joint name="wrist" type="continuous">
    <parent link="forearm"/>
    <child link="hand"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="hand">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="hand"/>
    <child link="tool"/>
    <origin xyz="0.1 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
)";

// Lines of kBaseUrdf: 3 material grey, 5 joint base_joint, 10 link base (12 inertial origin,
// 13 mass, 14 inertia, 18 box), 22 joint shoulder (25 origin, 26 axis, 27 limit), 29 link
// upper_arm (31 inertial origin, 32 mass, 33 inertia, 37 cylinder), 40 joint elbow (43
// origin, 44 axis, 45 limit), 47 link forearm (49 mass, 50 inertia), 53 joint wrist (56 axis),
// 58 link hand, 64 joint tool_joint, 69 link tool.
std::vector<BadFile> MalformedUrdfFiles() {
  const std::string base_mass = R"(<mass value="100"/>)";
  const std::string arm_mass = R"(<mass value="5"/>)";
  const std::string base_inertia = R"(ixx="10" ixy="0" ixz="0" iyy="10" iyz="0" izz="10")";
  const std::string arm_inertia = R"(ixx="0.01" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="0.4")";
  const std::string shoulder_limit = R"(<limit lower="-1.5" upper="1.5" effort="50" velocity="1"/>)";
  const std::string elbow_limit = R"(<limit lower="0" upper="0.5" effort="100" velocity="0.2"/>)";
  const std::string base = "link 'base': ", arm = "link 'upper_arm': ",
                    forearm = "link 'forearm': ", shoulder = "joint 'shoulder': ",
                    elbow = "joint 'elbow': ", wrist = "joint 'wrist': ";
  return {
      // Mass and inertia.
      {"negative_mass", base_mass, R"(<mass value="-3"/>)", "13", base, "inertial/mass",
       {"must be > 0", "got -3"}},
      {"zero_mass", arm_mass, R"(<mass value="0"/>)", "32", arm, "inertial/mass",
       {"must be > 0", "got 0"}},
      {"mass_not_a_number", arm_mass, R"(<mass value="heavy"/>)", "32", arm,
       "inertial/mass/value", {"must be 1 finite number", "got 'heavy'"}},
      {"mass_nan", arm_mass, R"(<mass value="nan"/>)", "32", arm, "inertial/mass/value",
       {"finite", "got 'nan'"}},
      {"mass_overflows", base_mass, R"(<mass value="1e400"/>)", "13", base,
       "inertial/mass/value", {"finite", "got '1e400'"}},
      {"inertia_not_positive_definite", base_inertia,
       R"(ixx="-10" ixy="0" ixz="0" iyy="10" iyz="0" izz="10")", "14", base, "inertial/inertia",
       {"positive definite", "(-10, 10, 10)"}},
      {"inertia_triangle_inequality", arm_inertia,
       R"(ixx="0.01" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="1")", "33", arm, "inertial/inertia",
       {"triangle inequality", "got principal moments"}},
      {"inertia_infinite", arm_inertia,
       R"(ixx="0.01" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="-inf")", "33", arm,
       "inertial/inertia/izz", {"must be 1 finite number", "got '-inf'"}},
      {"inertia_missing_attribute", arm_inertia, R"(ixx="0.01" ixz="0" iyy="0.4" iyz="0" izz="0.4")",
       "29", arm, "inertia", {"missing ixy attribute"}},
      {"inertial_missing",
       "<inertial>\n      <mass value=\"2\"/>\n      <inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" "
       "iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/>\n    </inertial>",
       "", "47", forearm, "inertial", {"is required", "none found"}},
      {"inertial_origin_two_numbers", R"(<origin xyz="0.5 0 0"/>
      <mass value="5"/>)", R"(<origin xyz="0.5 0"/>
      <mass value="5"/>)", "31", arm, "inertial/origin/xyz", {"must be 3 finite numbers", "got '0.5 0'"}},
      {"inertial_origin_rpy_word", R"(<origin xyz="0 0 0" rpy="0 0 0"/>
      <mass)", R"(<origin xyz="0 0 0" rpy="0 0 x"/>
      <mass)", "12", base, "inertial/origin/rpy", {"must be 3 finite numbers", "got '0 0 x'"}},
      // Joints.
      {"joint_type_unknown", R"(type="revolute")", R"(type="hinge")", "22", shoulder, "type",
       {"must be revolute, continuous, prismatic or fixed", "got 'hinge'"}},
      {"floating_joint_in_the_arm", R"(type="prismatic")", R"(type="floating")", "40", elbow,
       "type 'floating'", {"only from link 'world' to the base", "got parent link 'upper_arm'"}},
      {"planar_joint_in_the_arm", R"(type="continuous")", R"(type="planar")", "53", wrist,
       "type 'planar'", {"only from link 'world' to the base", "got parent link 'forearm'"}},
      {"world_joint_continuous", R"(type="floating")", R"(type="continuous")", "5",
       "joint 'base_joint': ", "type", {"must be floating, planar or fixed", "got 'continuous'"}},
      {"axis_zero", R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="0 0 0"/>)", "26", shoulder, "axis/xyz",
       {"non-zero vector", "got (0, 0, 0)"}},
      {"axis_two_numbers", R"(<axis xyz="0 1 0"/>)", R"(<axis xyz="0 1"/>)", "56", wrist,
       "axis/xyz", {"must be 3 finite numbers", "got '0 1'"}},
      {"joint_origin_infinite", R"(<origin xyz="1 0 0"/>)", R"(<origin xyz="1 inf 0"/>)", "43",
       elbow, "origin/xyz", {"must be 3 finite numbers", "got '1 inf 0'"}},
      {"revolute_without_limit", shoulder_limit, "", "22", shoulder, "limit",
       {"is required for a revolute joint", "none found"}},
      {"prismatic_without_limit", elbow_limit, "", "40", elbow, "limit",
       {"is required for a prismatic joint", "none found"}},
      {"limit_without_effort", shoulder_limit, R"(<limit lower="-1.5" upper="1.5" velocity="1"/>)",
       "27", shoulder, "limit/effort", {"is required", "none found"}},
      {"limit_without_velocity", elbow_limit, R"(<limit lower="0" upper="0.5" effort="100"/>)",
       "45", elbow, "limit/velocity", {"is required", "none found"}},
      {"limit_lower_above_upper", shoulder_limit,
       R"(<limit lower="2" upper="1.5" effort="50" velocity="1"/>)", "27", shoulder,
       "limit/lower must be <= limit/upper", {"got lower 2, upper 1.5"}},
      {"limit_velocity_negative", elbow_limit,
       R"(<limit lower="0" upper="0.5" effort="100" velocity="-0.2"/>)", "45", elbow,
       "limit/velocity", {"must be >= 0", "got -0.2"}},
      {"limit_effort_negative", shoulder_limit,
       R"(<limit lower="-1.5" upper="1.5" effort="-50" velocity="1"/>)", "27", shoulder,
       "limit/effort", {"must be >= 0", "got -50"}},
      {"limit_lower_word", elbow_limit,
       R"(<limit lower="zero" upper="0.5" effort="100" velocity="0.2"/>)", "45", elbow,
       "limit/lower", {"must be 1 finite number", "got 'zero'"}},
      {"parent_link_unknown", R"(<parent link="base"/>)", R"(<parent link="bsae"/>)", "23",
       shoulder, "parent/link", {"must name a link of this file", "got 'bsae'"}},
      {"child_link_missing", R"(<child link="forearm"/>)", "", "40", elbow, "child/link",
       {"is required", "none found"}},
      {"child_link_unknown", R"(<child link="hand"/>)", R"(<child link="palm"/>)", "55", wrist,
       "child/link", {"must name a link of this file", "got 'palm'"}},
      {"mimic_joint", R"(<axis xyz="0 1 0"/>)", R"(<axis xyz="0 1 0"/><mimic joint="elbow"/>)",
       "56", wrist, "mimic", {"is not supported"}},
      // The tree.
      {"link_name_twice", R"(<link name="hand">)", R"(<link name="forearm">)", "58", forearm,
       "name must be unique", {"(the first at line 47)"}},
      {"joint_name_twice", R"(<joint name="wrist" type="continuous">)",
       R"(<joint name="elbow" type="continuous">)", "53", elbow, "name must be unique",
       {"(the first at line 40)"}},
      {"link_with_two_parents", R"(<child link="tool"/>)", R"(<child link="hand"/>)", "64",
       "joint 'tool_joint': ", "child link 'hand' already has parent joint 'wrist' (line 53)",
       {"URDF is a tree"}},
      {"kinematic_loop", "type=\"floating\">\n    <parent link=\"world\"/>",
       "type=\"fixed\">\n    <parent link=\"tool\"/>", "5", "joint 'base_joint': ",
       "closes the kinematic loop 'base' -> ", {"loops are not supported"}},
      {"second_root", R"(<link name="tool"/>)", R"(<link name="tool"/><link name="spare"/>)", "69",
       "link 'spare': ", "has no parent joint", {"one tree with one root"}},
      {"link_without_name", R"(<link name="tool"/>)", R"(<link/>)", "69", "", "link: name",
       {"is required, none found"}},
      // Visuals and materials.
      {"box_two_numbers", R"(<box size="1 1 1"/>)", R"(<box size="1 1"/>)", "18", base,
       "visual/geometry/box/size", {"must be 3 finite numbers", "got '1 1'"}},
      {"cylinder_radius_word", R"(radius="0.05")", R"(radius="thin")", "37", arm,
       "visual/geometry/cylinder/radius", {"must be 1 finite number", "got 'thin'"}},
      {"color_three_numbers", R"(rgba="0.5 0.5 0.5 1")", R"(rgba="0.5 0.5 0.5")", "3",
       "material 'grey': ", "color/rgba", {"must be 4 finite numbers", "got '0.5 0.5 0.5'"}},
      {"geometry_empty", R"(<geometry><cylinder radius="0.05" length="1"/></geometry>)",
       "<geometry/>", "29", arm, "Geometry", {"urdfdom could not read it", "no child element"}},
      // The document.
      {"root_not_robot", "<robot name=\"table\">", "<model name=\"m\"/>\n<robot name=\"table\">",
       "2", "", "the root element must be <robot>", {"got <model>"}},
      {"robot_without_name", "<robot name=\"table\">", "<robot>", "2", "", "robot: name",
       {"is required, none found"}},
      {"xml_syntax_error", "  </joint>\n  <link name=\"tool\"/>", "  <link name=\"tool\"/>", "69",
       "", "XML syntax error", {"end tag"}},
  };
}

TEST(CliTable, MalformedUrdfFilesExitTwoNamingFileLineAndField) {
  const std::vector<BadFile> cases = MalformedUrdfFiles();
  EXPECT_GE(cases.size(), 30u);
  ExpectEveryFileRejected({"robot"}, kBaseUrdf, "urdf", cases);
}

// ---- Scenario YAML through `iac run FILE.yaml`: the hook -----------------------------------
//
// When `iac run FILE.yaml` exists: put a valid scenario into kBaseScenario and at least 30
// edits of it into MalformedScenarioFiles(), e.g.
//   {"duration_negative", "duration: 10", "duration: -3", "4:11", "duration: ",
//    "expected a number > 0", {"got -3"}},
// (POSITION is LINE:COLUMN and WHERE the key path, as InputError prints them), and the test
// below runs them through `iac run FILE.yaml` (change the command if the CLI spells it
// otherwise). Until then it is skipped.
const char kBaseScenario[] = "";

std::vector<BadFile> MalformedScenarioFiles() { return {}; }

TEST(CliTable, MalformedScenarioFilesExitTwoNamingFilePositionAndField) {
  if (std::string(kBaseScenario).empty()) {
    GTEST_SKIP() << "`iac run FILE.yaml` does not exist yet: fill kBaseScenario and "
                    "MalformedScenarioFiles() (tests/cli/cli_table_test.cc)";
  }
  const std::vector<BadFile> cases = MalformedScenarioFiles();
  EXPECT_GE(cases.size(), 30u);
  ExpectEveryFileRejected({"run"}, kBaseScenario, "yaml", cases);
}

}  // namespace
}  // namespace iac
