// Table-driven tests of the `iac` program on malformed input files: each case is an edit of a
// valid base file, written to disk and given to the program, which must exit 2 with a
// message that names the file, the position and the field.
//
//   URDF: `iac robot FILE.urdf` (plant/urdf/urdf_loader.h's messages: FILE:LINE: link|joint
//   'NAME': FIELD ...).
//   Scenario YAML: `iac run FILE.yaml` (diagrams/scenario/scenario_reader.h's messages:
//   FILE:LINE:COLUMN: KEY.PATH: ...).
//   `--set KEY.PATH=VALUE` on a valid file: `--set KEY.PATH: ...` (a set value has no line).

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/cli/iac_process.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

using ::testing::HasSubstr;
using testing::IacOutput;
using ::testing::StartsWith;

const testing::ScratchDir& TableScratch() {
  static const testing::ScratchDir dir("cli_table_test");
  return dir;
}

/// Runs the iac program (IAC_PROGRAM) with `args` to its end.
IacOutput RunIac(const std::vector<std::string>& args) {
  const IacOutput output = testing::RunIac(args, TableScratch().path());
  if (output.status == -1) ADD_FAILURE() << "iac did not exit normally: " << output.err;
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
  const std::string path = (TableScratch().path() / name).string();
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
  const IacOutput accepted = RunIac(args);
  ASSERT_EQ(accepted.status, 0) << "the base file is rejected: " << accepted.err;
  for (const BadFile& bad : cases) {
    SCOPED_TRACE(bad.name);
    const std::string path =
        WriteFile(bad.name + "." + extension, EditedOnce(base, bad.from, bad.to));
    args.back() = path;
    const IacOutput output = RunIac(args);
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
namespace urdf {

const std::string base_mass = R"(<mass value="100"/>)";
const std::string arm_mass = R"(<mass value="5"/>)";
const std::string base_inertia = R"(ixx="10" ixy="0" ixz="0" iyy="10" iyz="0" izz="10")";
const std::string arm_inertia = R"(ixx="0.01" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="0.4")";
const std::string shoulder_limit = R"(<limit lower="-1.5" upper="1.5" effort="50" velocity="1"/>)";
const std::string elbow_limit = R"(<limit lower="0" upper="0.5" effort="100" velocity="0.2"/>)";
const std::string base = "link 'base': ", arm = "link 'upper_arm': ", forearm = "link 'forearm': ",
                  shoulder = "joint 'shoulder': ", elbow = "joint 'elbow': ",
                  wrist = "joint 'wrist': ";
// clang-format off
const std::vector<BadFile> kMalformedFiles = {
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
    {"inertia_missing_attribute", arm_inertia,
     R"(ixx="0.01" ixz="0" iyy="0.4" iyz="0" izz="0.4")",
     "29", arm, "inertia", {"missing ixy attribute"}},
    {"inertial_missing",
     "<inertial>\n      <mass value=\"2\"/>\n      <inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" "
     "iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/>\n    </inertial>",
     "", "47", forearm, "inertial", {"has no mass", "give one of them one"}},
    {"inertial_origin_two_numbers", R"(<origin xyz="0.5 0 0"/>
      <mass value="5"/>)", R"(<origin xyz="0.5 0"/>
      <mass value="5"/>)", "31", arm, "inertial/origin/xyz",
     {"must be 3 finite numbers", "got '0.5 0'"}},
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
     "56", wrist, "mimic", {"is on the chain from the base", "a coordinate of its own"}},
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
    {"not_utf8", R"(<link name="tool"/>)", "<link name=\"tool\"/>\n<!-- \xCE", "70", "",
     "the text must be UTF-8 without NUL bytes",
     {"got byte 0xCE at byte 6 of the line, which begins no UTF-8 character"}},
};
// clang-format on

}  // namespace urdf

TEST(CliTable, ARobotWithoutAMovingJointExitsTwoSayingWhy) {
  const std::string rigid = R"(<robot name="quadrotor">
  <link name="body"><inertial><mass value="2"/>
    <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.2"/></inertial></link>
  <link name="camera"/>
  <joint name="mount" type="fixed"><parent link="body"/><child link="camera"/></joint>
</robot>
)";
  const std::string path = WriteFile("rigid.urdf", rigid);
  const IacOutput output = RunIac({"robot", path});
  EXPECT_EQ(output.status, 2) << output.err;
  EXPECT_EQ(output.err, "error: " + path +
                            ": the robot has no revolute, continuous or prismatic joint between "
                            "its base 'body' and its end effector 'camera' (the links are one "
                            "rigid body): IAC flies an arm, which needs at least one moving "
                            "joint\n");
  EXPECT_EQ(output.out, "");
}

TEST(CliTable, MalformedUrdfFilesExitTwoNamingFileLineAndField) {
  const std::vector<BadFile>& cases = urdf::kMalformedFiles;
  EXPECT_GE(cases.size(), 30u);
  ExpectEveryFileRejected({"robot"}, kBaseUrdf, "urdf", cases);
}

// ---- Scenario YAML through `iac run FILE.yaml` ---------------------------------------------

// A valid scenario that sets most keys, 0.05 s long (the base run is cheap). Its lines:
// 1 name, 4 robot.urdf, 5 robot.base, 7 robot.initial.joints, 9 payloads[0], 10 task,
// 12 path.start, 14 path.segments[0] (a line), 15 path.segments[1] (a hold), 17
// path.obstacles[0], 19 controller.law, 20 gains, 21 sample_period, 23 model.payloads,
// 25 adaptation.kind, 26 k0, 27 reset_period, 29 integrator.scheme, 30 fixed_step,
// 31 duration, 33 logging.period, 34 logging.signals, 35 divergence, 36 plant.
const char kBaseScenario[] = R"(name: table
description: a valid scenario, edited by each case of the table
robot:
  urdf: paper
  base: {mass: 500, inertia: 41.5}
  initial:
    joints: [0, 2.0943951023931953]
payloads:
  - {name: payload, frame: tool, mass: 5, release_time: 0.02}
task: {kind: planar_position, frame: tool}
path:
  start: [1.5, 1.7320508075688772]
  segments:
    - line: {to: [1.6, 1.8], duration: 0.03, accel: 0.5, decel: 0.25}
    - hold: {duration: 0.02}
  obstacles:
    - {center: [1.8, 1.9], radius: 0.08}
controller:
  law: paper
  gains: {kp: [4, 4], kv: [4, 4]}
  sample_period: 0.001
  model:
    payloads: [{name: payload, frame: tool, mass: 5}]
adaptation:
  kind: integrated
  k0: 50
  reset_period: 0.1
integrator:
  scheme: rk4
  fixed_step: 0.001
duration: 0.05
logging:
  period: 0.001
  signals: [tracking]
divergence: {error: 1, torque: 1e6}
plant: {engine: simbody}
)";

// POSITION is LINE:COLUMN (1-based, at the value, or at the key for a key's own mistake),
// WHERE the key path and ": " ("" at the root).
namespace scenario {

const std::string segments =
    "  segments:\n    - line: {to: [1.6, 1.8], duration: 0.03, accel: 0.5, decel: 0.25}\n"
    "    - hold: {duration: 0.02}\n";
const std::string robot =
    "robot:\n  urdf: paper\n  base: {mass: 500, inertia: 41.5}\n  initial:\n"
    "    joints: [0, 2.0943951023931953]\n";
// clang-format off
const std::vector<BadFile> kMalformedFiles = {
    // The document.
    {"syntax_unclosed_flow", "kp: [4, 4]", "kp: [4, 4", "20:32", "", "invalid YAML",
     {"illegal flow end"}},
    {"syntax_stray_comma", "name: table", ", name: table", "1:1", "", "invalid YAML",
     {"',' cannot start a value"}},
    {"tab_indentation", "  law: paper", "\tlaw: paper", "19:1", "", "tab character",
     {"YAML indents with spaces"}},
    {"duplicate_key", "duration: 0.05", "duration: 0.05\nduration: 1", "32:1", "duration: ",
     "duplicate key 'duration'", {"(first at 31:1)"}},
    {"second_document", "plant: {engine: simbody}\n", "plant: {engine: simbody}\n---\nname: x\n",
     "38:1", "", "expected one YAML document", {"a second one here"}},
    {"unknown_top_key", "plant: {engine: simbody}", "plant: {engine: simbody}\ncolour: red",
     "37:1", "colour: ", "unknown key 'colour'", {"valid keys: name, description, robot"}},
    {"robot_missing", robot, "", "1:1", "", "robot", {"required"}},
    {"name_escapes_folder", "name: table", "name: ../evil", "1:7", "name: ", "file name",
     {"got '../evil'"}},
    // The robot.
    {"robot_file_missing", "urdf: paper", "urdf: nosuch", "4:9", "robot.urdf: ", "nosuch",
     {"cannot read the file"}},
    {"robot_outside_folder", "urdf: paper", "urdf: ../robots/paper.urdf", "4:9",
     "robot.urdf: ", "outside the scenario's folder", {"--allow-any-path"}},
    {"robot_absolute_path", "urdf: paper", "urdf: /etc/passwd", "4:9", "robot.urdf: ",
     "outside the scenario's folder", {"'/etc/passwd'"}},
    {"base_mass_zero", "mass: 500", "mass: 0", "5:16", "robot.base.mass: ", "> 0", {"got 0"}},
    {"base_inertia_two_numbers", "inertia: 41.5", "inertia: [1, 2]", "5:30",
     "robot.base.inertia: ", "3 numbers", {"got 2"}},
    {"initial_joints_one_number", "joints: [0, 2.0943951023931953]", "joints: [0]", "7:13",
     "robot.initial.joints: ", "2 numbers", {"got 1"}},
    // Payloads and the task.
    {"payload_negative_mass", "tool, mass: 5, release", "tool, mass: -5, release", "9:40",
     "payloads[0].mass: ", ">= 0", {"got -5"}},
    {"payload_unknown_frame", "frame: tool, mass: 5, release", "frame: hand, mass: 5, release",
     "9:28", "payloads[0].frame: ", "no frame 'hand'", {"'tool'"}},
    {"payload_misspelt_key", "release_time: 0.02", "relase_time: 0.02", "9:43",
     "payloads[0].relase_time: ", "unknown key 'relase_time'",
     {"did you mean 'release_time'?"}},
    {"task_kind_unknown", "kind: planar_position", "kind: cube", "10:14", "task.kind: ",
     "planar_position, position, pose", {"got 'cube'"}},
    {"task_frame_unknown", "planar_position, frame: tool", "planar_position, frame: nose",
     "10:38", "task.frame: ", "nose", {}},
    // The path.
    {"start_one_number", "start: [1.5, 1.7320508075688772]", "start: [1.5]", "12:10",
     "path.start: ", "2 numbers", {"got 1"}},
    {"segments_empty", segments, "  segments: []\n", "13:13", "path.segments: ", "at least 1",
     {}},
    {"segment_unknown_kind", "- hold: {duration: 0.02}", "- spiral: {duration: 0.02}", "15:7",
     "path.segments[1].spiral: ", "unknown key 'spiral'", {"line, arc, hold"}},
    {"line_accel_decel", "accel: 0.5", "accel: 0.8", "14:13", "path.segments[0].line: ",
     "accel + decel must be <= 1", {}},
    {"hold_duration_zero", "hold: {duration: 0.02}", "hold: {duration: 0}", "15:24",
     "path.segments[1].hold.duration: ", "> 0", {"got 0"}},
    {"attitude_on_planar_task", "hold: {duration: 0.02}",
     "hold: {duration: 0.02, attitude: [1, 0, 0, 0]}", "15:40",
     "path.segments[1].hold.attitude: ", "pose task", {}},
    {"obstacle_radius_negative", "radius: 0.08", "radius: -1", "17:36",
     "path.obstacles[0].radius: ", "> 0", {"got -1"}},
    // The controller and the adaptation.
    {"law_unknown", "law: paper", "law: magic", "19:8", "controller.law: ", "paper, extended",
     {"got 'magic'"}},
    {"kp_three_numbers", "kp: [4, 4]", "kp: [4, 4, 4]", "20:15", "controller.gains.kp: ",
     "2 numbers", {"got 3"}},
    {"kv_negative", "kv: [4, 4]", "kv: [4, -4]", "20:31", "controller.gains.kv[1]: ", ">= 0",
     {"got -4"}},
    {"sample_period_zero", "sample_period: 0.001", "sample_period: 0", "21:18",
     "controller.sample_period: ", "> 0", {"got 0"}},
    {"misspelt_key", "sample_period: 0.001", "sample_perod: 0.001", "21:3",
     "controller.sample_perod: ", "unknown key 'sample_perod'",
     {"did you mean 'sample_period'?"}},
    {"model_payload_not_a_map", "payloads: [{name: payload, frame: tool, mass: 5}]",
     "payloads: [5]", "23:16", "controller.model.payloads[0]: ", "a map", {}},
    {"adaptation_kind_unknown", "kind: integrated", "kind: sometimes", "25:9",
     "adaptation.kind: ", "none, integrated", {"got 'sometimes'"}},
    {"k0_negative", "k0: 50", "k0: -50", "26:7", "adaptation.k0: ", "> 0", {"got -50"}},
    {"reset_period_word", "reset_period: 0.1", "reset_period: often", "27:17",
     "adaptation.reset_period: ", "a number", {"got 'often'"}},
    // Integration, logging, the rest.
    {"integrator_unknown", "scheme: rk4", "scheme: euler", "29:11", "integrator.scheme: ",
     "rk4, dopri5", {"got 'euler'"}},
    {"fixed_step_longer_than_sample", "fixed_step: 0.001", "fixed_step: 0.01", "1:1", "",
     "integrator.fixed_step (0.01 s) must be <= controller.sample_period (0.001 s)", {}},
    {"duration_negative", "duration: 0.05", "duration: -3", "31:11", "duration: ", "> 0",
     {"got -3"}},
    {"duration_infinite", "duration: 0.05", "duration: .inf", "31:11", "duration: ", "finite",
     {}},
    {"logging_period_zero", "  period: 0.001", "  period: 0", "33:11", "logging.period: ",
     "> 0", {"got 0"}},
    {"logging_signal_unknown", "signals: [tracking]", "signals: [colours]", "34:13",
     "logging.signals[0]: ", "tracking", {"got 'colours'"}},
    {"divergence_error_zero", "error: 1,", "error: 0,", "35:21", "divergence.error: ", "> 0",
     {"got 0"}},
    {"engine_unknown", "engine: simbody", "engine: ode", "36:17", "plant.engine: ",
     "simbody, mujoco", {"got 'ode'"}},
};
// clang-format on

}  // namespace scenario

TEST(CliTable, MalformedScenarioFilesExitTwoNamingFilePositionAndField) {
  const std::vector<BadFile>& cases = scenario::kMalformedFiles;
  EXPECT_GE(cases.size(), 30u);
  const std::string out = (TableScratch().path() / "scenario_out").string();
  ExpectEveryFileRejected({"run", "--out", out}, kBaseScenario, "yaml", cases);
}

// ---- `--set KEY.PATH=VALUE` through `iac run FILE.yaml --set ...` ------------------------

/// One bad `--set` on the valid kBaseScenario: the program must exit 2, print nothing on
/// stdout, write nothing, and print `error: --set FIELD: ` (a --set value has no line and
/// column: the key path it sets is its position; `error: --set: ` when the path itself is
/// malformed, quoted in the message) and then a message containing every one of `words`.
struct BadSet {
  std::string name;
  std::string assignment;
  std::string field;  ///< the key path the message names ("" for a malformed path)
  std::vector<std::string> words;
};

// clang-format off
const std::vector<BadSet> kMalformedSetValues = {
    // The assignment itself.
    {"no_equals", "duration", "", {"expected KEY.PATH=VALUE, got 'duration'"}},
    {"no_path", "=3", "", {"expected a key path like gains.kp[1] before '='"}},
    {"empty_key", "controller..law=paper", "", {"got 'controller..law'"}},
    {"index_not_a_number", "kp[x]=1", "", {"got 'controller.gains.kp[x]'"}},
    {"index_negative", "kp[-1]=1", "", {"got 'controller.gains.kp[-1]'"}},
    {"index_unclosed", "kp[1=1", "", {"got 'controller.gains.kp[1'"}},
    {"no_value", "duration=", "duration", {"expected a value after '='"}},
    {"value_unclosed_flow", "duration=[1", "duration", {"invalid value '[1'", "invalid YAML"}},
    {"value_unclosed_map", "controller={law: paper", "controller", {"invalid YAML"}},
    {"value_stray_comma", "duration=,", "duration", {"',' cannot start a value"}},
    {"value_two_documents", "duration=1\n---\n2", "duration", {"expected one YAML document"}},
    // Where the path goes.
    {"unknown_key", "nope=1", "nope", {"unknown key 'nope'", "valid keys: name, description"}},
    {"unknown_nested_key", "controller.gain.kp=1", "controller.gain",
     {"unknown key 'gain'", "did you mean 'gains'?"}},
    {"index_past_the_end", "kp[2]=1", "controller.gains.kp[2]",
     {"index 2 is past the end of 'controller.gains.kp' (2 items)"}},
    {"index_into_a_scalar", "duration[0]=1", "duration[0]",
     {"'duration' is a scalar ('0.05'), so it has no item [0]"}},
    {"key_into_a_scalar", "duration.x=1", "duration.x",
     {"'duration' is a scalar ('0.05'), so it has no key 'x'"}},
    {"key_into_a_sequence", "payloads.mass=1", "payloads.mass",
     {"'payloads' is a sequence, so it has no key 'mass'"}},
    {"payload_past_the_end", "payloads[3].mass=1", "payloads[3].mass",
     {"past the end of 'payloads' (1 items)"}},
    // The value, checked like the file's.
    {"duration_negative", "duration=-3", "duration", {"> 0", "got -3"}},
    {"alias_duration_negative", "t_end=-3", "duration", {"> 0", "got -3"}},
    {"duration_word", "duration=fast", "duration", {"a number", "got 'fast'"}},
    {"duration_nan", "duration=.nan", "duration", {"finite"}},
    {"duration_a_map", "duration={a: 1}", "duration", {"a number", "got a map"}},
    {"kp_three_numbers", "kp=[1, 2, 3]", "controller.gains.kp", {"2 numbers", "got 3"}},
    {"kp_item_negative", "kp[1]=-1", "controller.gains.kp[1]", {">= 0", "got -1"}},
    {"law_unknown", "law=magic", "controller.law", {"paper, extended", "got 'magic'"}},
    {"controller_not_a_map", "controller=5", "controller", {"a map"}},
    {"adaptation_unknown", "adaptation=sometimes", "adaptation.kind", {"none, integrated"}},
    {"k0_zero", "k0=0", "adaptation.k0", {"> 0", "got 0"}},
    {"payload_mass_negative", "payload_mass=-5", "payloads[0].mass", {">= 0", "got -5"}},
    {"release_time_word", "release_time=soon", "payloads[0].release_time", {"got 'soon'"}},
    {"robot_file_missing", "robot.urdf=nosuch", "robot.urdf", {"nosuch", "cannot read the file"}},
    {"robot_outside_folder", "robot.urdf=../robots/paper.urdf", "robot.urdf",
     {"outside the scenario's folder", "--allow-any-path"}},
    {"robot_absolute_path", "robot.urdf=/etc/passwd", "robot.urdf",
     {"outside the scenario's folder"}},
    {"name_escapes_folder", "name=../evil", "name", {"file name", "got '../evil'"}},
    {"start_one_number", "path.start=[1]", "path.start", {"2 numbers", "got 1"}},
    {"integrator_unknown", "integrator=euler", "integrator.scheme", {"rk4, dopri5"}},
    {"log_period_zero", "log_period=0", "logging.period", {"> 0"}},
    {"signal_unknown", "logging.signals=[colours]", "logging.signals[0]", {"got 'colours'"}},
    {"engine_unknown", "plant=ode", "plant.engine", {"simbody, mujoco"}},
};
// clang-format on

TEST(CliTable, MalformedSetValuesExitTwoNamingSetAndKeyPath) {
  const std::vector<BadSet>& cases = kMalformedSetValues;
  EXPECT_GE(cases.size(), 30u);
  const std::string base = WriteFile("set_base.yaml", kBaseScenario);
  const std::string out = (TableScratch().path() / "set_out").string();
  ASSERT_EQ(RunIac({"run", "--out", out, base, "--set", "duration=0.02"}).status, 0);
  std::filesystem::remove_all(out);
  for (const BadSet& bad : cases) {
    SCOPED_TRACE(bad.name);
    const IacOutput output = RunIac({"run", "--out", out, base, "--set", bad.assignment});
    EXPECT_EQ(output.status, 2) << output.err;
    const std::string where = bad.field.empty() ? "" : " " + bad.field;
    EXPECT_THAT(output.err, StartsWith("error: --set" + where + ": ")) << bad.name;
    for (const std::string& word : bad.words) EXPECT_THAT(output.err, HasSubstr(word)) << bad.name;
    EXPECT_EQ(output.out, "") << bad.name;
    EXPECT_FALSE(std::filesystem::exists(out)) << bad.name << ": a rejected run wrote files";
  }
}

}  // namespace
}  // namespace iac
