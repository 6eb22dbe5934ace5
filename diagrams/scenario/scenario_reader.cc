#include "diagrams/scenario/scenario_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "blocks/control/damped_least_squares.h"
#include "blocks/control/operational_pd_law.h"
#include "diagrams/scenario/scenario_path.h"
#include "diagrams/scenario/scenario_writer.h"
#include "diagrams/scenario/signal_groups.h"
#include "framework/number_text.h"

namespace iac {

namespace {

/// A run's name, which names its files: letters, digits, '.', '_' and '-', not starting
/// with '.', so that it cannot reach outside the output folder.
std::string FileStem(const YamlNode& node) {
  const std::string name = node.String();
  const bool safe =
      !name.empty() && name.size() <= 100 && name[0] != '.' &&
      std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
      });
  if (!safe) {
    throw node.Error(
        "expected a file name of letters, digits, '.', '_' and '-' (not starting "
        "with '.', at most 100 characters), got '" +
        name + "'");
  }
  return name;
}

const Bounds kPositive = Bounds::Above(0.0);
const Bounds kNonNegative = Bounds::AtLeast(0.0);

/// A number I (the flat disc (I/2, I/2, I) about z, the planar convention), three principal
/// moments, or a 3 x 3 matrix; kg m^2.
Eigen::Matrix3d ReadInertia(const YamlNode& node) {
  if (node.yaml().IsScalar()) {
    const double I = node.Number(kPositive);
    return Eigen::Vector3d(0.5 * I, 0.5 * I, I).asDiagonal();
  }
  if (node.yaml().IsSequence() && node.Size() > 0 && node.Item(0).yaml().IsScalar()) {
    return node.Vector(3, kPositive).asDiagonal();
  }
  return node.Matrix3();
}

/// A number for every axis, or one per axis.
Eigen::VectorXd ReadGains(const YamlNode& node, int size) {
  if (node.yaml().IsScalar()) return Eigen::VectorXd::Constant(size, node.Number(kNonNegative));
  return node.Vector(size, kNonNegative);
}

/// A time in s; null (~) or a negative number (the old "-1: never") mean none.
std::optional<double> ReadOptionalTime(const YamlNode& node) {
  if (node.yaml().IsNull()) return std::nullopt;
  const double t = node.Number();
  if (t < 0.0) return std::nullopt;
  return t;
}

/// "simbody" or "mujoco" (plant.engine, controller.model.engine).
PlantEngine ReadEngine(const YamlNode& node) {
  return node.Choice<PlantEngine>(
      {{"simbody", PlantEngine::kSimbody}, {"mujoco", PlantEngine::kMujoco}});
}

/// Runs `check` and turns a RobotModelError or std::invalid_argument it throws into an
/// InputError at `node`.
template <class Check>
auto AtNode(const YamlNode& node, Check check) -> decltype(check()) {
  try {
    return check();
  } catch (const InputError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw node.Error(e.what());
  }
}

}  // namespace

const std::map<std::string, std::string>& ScenarioReader::Aliases() {
  static const std::map<std::string, std::string> aliases{
      {"t_end", "duration"},
      {"spacecraft_mass", "robot.base.mass"},
      {"spacecraft_inertia", "robot.base.inertia"},
      {"payload_mass", "payloads[0].mass"},
      {"release_time", "payloads[0].release_time"},
      {"model_payload_mass", "controller.model.payloads[0].mass"},
      {"law", "controller.law"},
      {"extended_form", "controller.extended_form"},
      {"kp", "controller.gains.kp"},
      {"kv", "controller.gains.kv"},
      {"sample_period", "controller.sample_period"},
      {"ext_singular_threshold", "controller.damping.singular_threshold"},
      {"ext_max_damping", "controller.damping.max_damping"},
      {"adaptation", "adaptation.kind"},
      {"estimator_form", "adaptation.form"},
      {"k0", "adaptation.k0"},
      {"reset_period", "adaptation.reset_period"},
      {"initial_estimate", "adaptation.initial_estimate"},
      {"alpha", "adaptation.alpha"},
      {"inverse_symmetry", "adaptation.inverse_symmetry"},
      {"plant", "plant.engine"},
      {"integrator", "integrator.scheme"},
      {"fixed_step", "integrator.fixed_step"},
      {"abs_tol", "integrator.abs_tol"},
      {"rel_tol", "integrator.rel_tol"},
      {"max_step", "integrator.max_step"},
      {"min_step", "integrator.min_step"},
      {"log_period", "logging.period"},
      {"divergence_error", "divergence.error"},
      {"divergence_torque", "divergence.torque"},
  };
  return aliases;
}

void ScenarioReader::ApplyOverrides(YAML::Node& tree, const std::string& source,
                                    const std::string& directory, const YamlOverrides& overrides,
                                    const PathPolicy& policy, RobotCache& robots) {
  if (overrides.empty()) return;
  const YAML::Node file = YAML::Clone(tree);
  overrides.ApplyTo(tree, [&] {
    try {
      ScenarioReader reader(policy, robots);
      return YAML::Load(WriteScenarioYaml(reader.Read(YamlNode(file, source), directory)));
    } catch (const std::exception&) {
      return YAML::Node(YAML::NodeType::Undefined);  // valid only with the overrides, perhaps
    }
  });
}

Scenario ScenarioReader::ReadFile(const std::string& path, const YamlOverrides& overrides,
                                  const PathPolicy& policy, RobotCache* robots) {
  YAML::Node tree = YamlNode::ParseFile(path);
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  const std::string directory = folder.empty() ? "." : folder.string();
  RobotCache own;
  RobotCache& cache = robots != nullptr ? *robots : own;
  ApplyOverrides(tree, path, directory, overrides, policy, cache);
  ScenarioReader reader(policy, cache);
  Scenario scenario = reader.Read(YamlNode(tree, path), directory);
  const YAML::Node& root = tree;  // const: operator[] does not insert
  if (!root.IsMap() || !root["name"]) scenario.name = std::filesystem::path(path).stem().string();
  return scenario;
}

Scenario ScenarioReader::ReadText(const std::string& text, const std::string& source,
                                  const std::string& directory, const YamlOverrides& overrides,
                                  const PathPolicy& policy, RobotCache* robots) {
  YAML::Node tree = YamlNode::ParseText(text, source);
  RobotCache own;
  RobotCache& cache = robots != nullptr ? *robots : own;
  ApplyOverrides(tree, source, directory, overrides, policy, cache);
  ScenarioReader reader(policy, cache);
  return reader.Read(YamlNode(tree, source), directory);
}

Scenario ScenarioReader::Read(const YamlNode& root, const std::string& directory) {
  const YamlNode map =
      root.Map({"name", "description", "robot", "payloads", "task", "path", "controller",
                "adaptation", "plant", "integrator", "duration", "logging", "divergence"});
  scenario_.directory = directory;
  if (const auto v = map.Optional("name")) scenario_.name = FileStem(*v);
  if (const auto v = map.Optional("description")) scenario_.description = v->String();
  ReadRobot(map.Required("robot"));
  if (const auto v = map.Optional("task")) ReadTask(*v);
  if (const auto v = map.Optional("payloads")) scenario_.payloads = ReadPayloads(*v);
  ReadPath(map.Required("path"));
  if (const auto v = map.Optional("controller")) ReadController(*v);
  if (const auto v = map.Optional("adaptation")) ReadAdaptation(*v);
  if (const auto v = map.Optional("plant")) {
    scenario_.plant = ReadEngine(v->Map({"engine"}).Required("engine"));
  }
  if (const auto v = map.Optional("integrator")) ReadIntegrator(*v);
  if (const auto v = map.Optional("duration")) scenario_.duration = v->Number(kPositive);
  if (const auto v = map.Optional("logging")) ReadLogging(*v);
  if (const auto v = map.Optional("divergence")) {
    const YamlNode d = v->Map({"error", "torque"});
    if (const auto e = d.Optional("error")) scenario_.divergence.error = e->Number(kPositive);
    if (const auto t = d.Optional("torque")) scenario_.divergence.torque = t->Number(kPositive);
  }
  Resolve(map);
  scenario_.loaded_robot = {scenario_.robot, scenario_.directory, robot_};
  return scenario_;
}

void ScenarioReader::ReadRobot(const YamlNode& node) {
  const YamlNode map = node.Map({"urdf", "end_effector", "base", "mount", "packages", "initial"});
  Scenario::Robot& robot = scenario_.robot;
  const YamlNode urdf = map.Required("urdf");
  robot.urdf = urdf.String();
  if (const auto v = map.Optional("end_effector")) robot.end_effector = v->String();
  if (const auto v = map.Optional("base")) {
    const YamlNode base = v->Map({"mass", "inertia"});
    if (const auto m = base.Optional("mass")) robot.base_mass = m->Number(kPositive);
    if (const auto i = base.Optional("inertia")) robot.base_inertia = ReadInertia(*i);
  }
  if (const auto v = map.Optional("mount")) robot.mount = ReadMount(*v);
  if (const auto v = map.Optional("packages")) ReadPackages(*v);
  AtNode(urdf, [&] { robot_ = robots_->Load(scenario_, policy_); });
  if (const auto v = map.Optional("initial")) ReadInitial(*v);
}

void ScenarioReader::ReadPackages(const YamlNode& node) {
  for (const auto& [name, folder] : node.Entries()) {
    const std::string path = folder.String();
    AtNode(folder, [&] {
      const std::filesystem::path directory =
          ResolvedPath(scenario_.directory, "the scenario's folder");
      const std::filesystem::path resolved = ResolvedPath(directory / path, path);
      if (!policy_.allow_any_path && !IsInside(directory, resolved)) {
        throw std::invalid_argument("'" + path + "' is outside the scenario's folder '" +
                                    directory.string() + "' (pass --allow-any-path to allow it)");
      }
    });
    scenario_.robot.packages[name] = path;
  }
}

Scenario::Mount ScenarioReader::ReadMount(const YamlNode& node) {
  const YamlNode map = node.Map({"spacecraft", "position", "rpy", "base", "plane_normal"});
  Scenario::Mount mount;
  const YamlNode spacecraft = map.Required("spacecraft").Map({"mass", "inertia", "size"});
  mount.mass = spacecraft.Required("mass").Number(kPositive);
  mount.inertia = Eigen::Matrix3d::Identity() * (mount.mass / 6.0);  // a uniform 1 m cube
  if (const auto v = spacecraft.Optional("inertia")) mount.inertia = ReadInertia(*v);
  if (const auto v = spacecraft.Optional("size")) mount.size = v->Vector(3, kPositive);
  if (const auto v = map.Optional("position")) mount.position = v->Vector(3);
  if (const auto v = map.Optional("rpy")) mount.rpy = v->Vector(3);
  if (const auto v = map.Optional("base")) {
    mount.base = v->Choice<BaseKind>({{"free", BaseKind::kFree}, {"planar", BaseKind::kPlanar}});
  }
  if (const auto v = map.Optional("plane_normal")) {
    if (mount.base != BaseKind::kPlanar) throw v->Error("plane_normal needs base: planar");
    mount.plane_normal = v->Vector(3);
    if (!(mount.plane_normal.norm() > 0.0)) throw v->Error("must be a non-zero vector");
  }
  return mount;
}

void ScenarioReader::ReadInitial(const YamlNode& node) {
  const YamlNode map = node.Map({"joints", "base", "velocity"});
  Scenario::Robot& robot = scenario_.robot;
  if (const auto v = map.Optional("joints")) robot.initial_joints = v->Vector(n());
  if (const auto v = map.Optional("base")) {
    const int nbq = robot_->num_q() - n();
    robot.initial_base = v->Vector(nbq);
    if (robot_->base_kind() == BaseKind::kFree &&
        std::abs(robot.initial_base.head<4>().norm() - 1.0) > 1e-6) {
      throw v->Error("expected a unit quaternion (w, x, y, z) first, got one of norm " +
                     NumberText(robot.initial_base.head<4>().norm()));
    }
  }
  if (const auto v = map.Optional("velocity")) robot.initial_velocity = v->Vector(robot_->num_v());
}

std::vector<Scenario::PayloadSpec> ScenarioReader::ReadPayloads(const YamlNode& node) const {
  std::vector<Scenario::PayloadSpec> payloads;
  for (const YamlNode& item : node.Items()) {
    payloads.push_back(ReadPayload(item));
    for (size_t j = 0; j + 1 < payloads.size(); ++j) {
      if (payloads[j].name == payloads.back().name) {
        throw item.Error("two payloads are named '" + payloads.back().name + "'");
      }
    }
  }
  return payloads;
}

Scenario::PayloadSpec ScenarioReader::ReadPayload(const YamlNode& node) const {
  const YamlNode map = node.Map({"name", "frame", "mass", "center_of_mass", "inertia", "position",
                                 "rpy", "grasp_time", "release_time"});
  Scenario::PayloadSpec p;
  if (const auto v = map.Optional("name")) p.name = v->String();
  if (const auto v = map.Optional("frame")) p.frame = v->String();
  AtNode(map.Optional("frame").value_or(map), [&] { robot_->frame(p.frame); });
  p.mass = map.Required("mass").Number(kNonNegative);
  if (const auto v = map.Optional("center_of_mass")) p.center_of_mass = v->Vector(3);
  if (const auto v = map.Optional("inertia")) p.inertia = ReadInertia(*v);
  if (const auto v = map.Optional("position")) p.position = v->Vector(3);
  if (const auto v = map.Optional("rpy")) p.rpy = v->Vector(3);
  if (const auto v = map.Optional("grasp_time")) p.grasp_time = ReadOptionalTime(*v);
  if (const auto v = map.Optional("release_time")) p.release_time = ReadOptionalTime(*v);
  if (p.mass > 0.0) AtNode(map, [&] { ToPayload(p).Validate(*robot_); });
  return p;
}

void ScenarioReader::ReadTask(const YamlNode& node) {
  const YamlNode map = node.Map({"kind", "frame", "offset"});
  Scenario::Task& task = scenario_.task;
  if (const auto v = map.Optional("kind")) {
    task.kind = v->Choice<TaskKind>({{"planar_position", TaskKind::kPlanarPosition},
                                     {"position", TaskKind::kPosition},
                                     {"pose", TaskKind::kPose}});
  }
  if (const auto v = map.Optional("frame")) {
    task.frame = v->String();
    AtNode(*v, [&] { robot_->frame(task.frame); });
  }
  if (const auto v = map.Optional("offset")) {
    const YamlNode offset = v->Map({"position", "rpy"});
    if (const auto p = offset.Optional("position")) task.offset_position = p->Vector(3);
    if (const auto r = offset.Optional("rpy")) task.offset_rpy = r->Vector(3);
  }
}

Eigen::VectorXd ScenarioReader::TaskPoint(const YamlNode& node) const {
  return node.Vector(scenario_.task.kind == TaskKind::kPlanarPosition ? 2 : 3);
}

Eigen::Vector4d ScenarioReader::UnitQuaternion(const YamlNode& node) const {
  if (scenario_.task.kind != TaskKind::kPose) {
    throw node.Error("an attitude needs a pose task (task.kind: pose)");
  }
  const Eigen::Vector4d q = node.Vector(4);
  if (std::abs(q.norm() - 1.0) > 1e-6) {
    throw node.Error("expected a unit quaternion (w, x, y, z), got one of norm " +
                     NumberText(q.norm()));
  }
  return q;  // kept as written (normalized where it is used), so files round-trip exactly
}

void ScenarioReader::ReadPath(const YamlNode& node) {
  const YamlNode map = node.Map({"start", "start_attitude", "segments", "obstacles"});
  Scenario::Path& path = scenario_.path;
  const bool pose = scenario_.task.kind == TaskKind::kPose;
  const auto start = map.Optional("start"), start_attitude = map.Optional("start_attitude");
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();  // where the task frame is at t = 0
  if (!start || (pose && !start_attitude)) X_WT = AtNode(map, [&] { return InitialTaskPose(); });
  if (start) {
    path.start = TaskPoint(*start);
  } else {
    path.start = scenario_.task.kind == TaskKind::kPlanarPosition
                     ? Eigen::VectorXd(X_WT.translation().head<2>())
                     : Eigen::VectorXd(X_WT.translation());
  }
  if (start_attitude) {
    path.start_attitude = UnitQuaternion(*start_attitude);
  } else if (pose) {
    const Eigen::Quaterniond q(X_WT.linear());
    const double sign = q.w() < 0.0 ? -1.0 : 1.0;
    path.start_attitude = sign * Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  }
  Eigen::VectorXd at = path.start;
  for (const YamlNode& item : map.Required("segments").Items(1)) {
    path.segments.push_back(ReadSegment(item, at));
    // Its geometry where the path is (a line's `from`, an arc's start off its centre).
    AtNode(item, [&] {
      at = MakeScenarioSegment(path.segments.back(), at, scenario_.task.kind)->end_point();
    });
  }
  if (const auto v = map.Optional("obstacles")) {
    for (const YamlNode& item : v->Items()) {
      const YamlNode o = item.Map({"center", "radius"});
      path.obstacles.push_back(
          {TaskPoint(o.Required("center")), o.Required("radius").Number(kPositive)});
    }
  }
}

Eigen::Isometry3d ScenarioReader::InitialTaskPose() const {
  const Scenario::Robot& r = scenario_.robot;
  const int nbq = robot_->num_q() - n();
  Eigen::VectorXd q = robot_->DefaultQ();
  if (r.initial_base.size() == nbq) q.head(nbq) = r.initial_base;
  if (r.initial_joints.size() == n()) q.tail(n()) = r.initial_joints;
  const Scenario::Task& task = scenario_.task;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.linear() = (Eigen::AngleAxisd(task.offset_rpy.z(), Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(task.offset_rpy.y(), Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(task.offset_rpy.x(), Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  offset.translation() = task.offset_position;
  const std::string& frame = task.frame.empty() ? robot_->end_effector_frame().name : task.frame;
  const Eigen::Isometry3d X_WT = robot_->FramePose(frame, q) * offset;
  // A planar task's coordinates are in the plane frame P of a planar base.
  return robot_->base_kind() == BaseKind::kPlanar ? robot_->base_pose().inverse() * X_WT : X_WT;
}

Scenario::Segment ScenarioReader::ReadSegment(const YamlNode& node,
                                              const Eigen::VectorXd& at) const {
  const YamlNode one = node.Map({"line", "arc", "hold"});
  const auto entries = one.Entries();
  if (entries.size() != 1) throw node.Error("expected exactly one of line, arc or hold");
  const auto& [kind, body] = entries.front();
  Scenario::Segment s;
  const YamlNode map =
      kind == "line"  ? body.Map({"from", "to", "by", "duration", "accel", "decel", "attitude"})
      : kind == "arc" ? body.Map({"center", "sweep", "normal", "duration", "attitude"})
                      : body.Map({"duration", "attitude"});
  if (kind == "line") {
    s.kind = Scenario::Segment::Kind::kLine;
    if (const auto v = map.Optional("from")) s.from = TaskPoint(*v);
    const auto to = map.Optional("to"), by = map.Optional("by");
    if (to.has_value() == by.has_value()) {
      throw map.Error("a line needs exactly one of to (where it ends) or by (how far it goes)");
    }
    s.to = to ? TaskPoint(*to) : Eigen::VectorXd(s.from.value_or(at) + TaskPoint(*by));
    const Bounds fraction = Bounds::AtLeast(0).AndAtMost(1);
    if (const auto v = map.Optional("accel")) s.accel = v->Number(fraction);
    if (const auto v = map.Optional("decel")) s.decel = v->Number(fraction);
    if (s.accel + s.decel > 1.0) throw map.Error("accel + decel must be <= 1");
  } else if (kind == "arc") {
    s.kind = Scenario::Segment::Kind::kArc;
    s.center = TaskPoint(map.Required("center"));
    s.sweep = map.Required("sweep").Number();
    if (s.sweep == 0.0) throw map.Required("sweep").Error("expected a nonzero sweep (rad)");
    if (const auto v = map.Optional("normal")) s.normal = v->Vector(3);
  } else {
    s.kind = Scenario::Segment::Kind::kHold;
  }
  s.duration = map.Required("duration").Number(kPositive);
  if (const auto v = map.Optional("attitude")) s.attitude = UnitQuaternion(*v);
  return s;
}

void ScenarioReader::ReadController(const YamlNode& node) {
  const YamlNode map = node.Map(
      {"law", "extended_form", "gains", "sample_period", "damping", "null_space", "model"});
  Scenario::Controller& c = scenario_.controller;
  ReadControllerLaw(map);
  if (const auto v = map.Optional("gains")) {
    const YamlNode gains = v->Map({"kp", "kv"});
    if (const auto kp = gains.Optional("kp")) c.kp = ReadGains(*kp, k());
    if (const auto kv = gains.Optional("kv")) c.kv = ReadGains(*kv, k());
  }
  if (const auto v = map.Optional("sample_period")) c.sample_period = v->Number(kPositive);
  if (const auto v = map.Optional("damping")) {
    const YamlNode d = v->Map({"singular_threshold", "max_damping"});
    if (const auto t = d.Optional("singular_threshold"))
      c.singular_threshold = t->Number(kPositive);
    if (const auto m = d.Optional("max_damping")) c.max_damping = m->Number(kPositive);
  }
  if (const auto v = map.Optional("null_space")) {
    const YamlNode ns = v->Map({"kp", "kv", "q_rest"});
    if (const auto kp = ns.Optional("kp")) c.null_kp = kp->Number(kNonNegative);
    if (const auto kv = ns.Optional("kv")) c.null_kv = kv->Number(kNonNegative);
    if (const auto q = ns.Optional("q_rest")) c.q_rest = q->Vector(n());
  }
  if (const auto v = map.Optional("model")) {
    const YamlNode model = v->Map({"payloads", "engine"});
    if (const auto p = model.Optional("payloads")) c.model_payloads = ReadPayloads(*p);
    if (const auto e = model.Optional("engine")) c.model_engine = ReadEngine(*e);
  }
}

void ScenarioReader::ReadControllerLaw(const YamlNode& map) {
  Scenario::Controller& c = scenario_.controller;
  if (const auto v = map.Optional("law")) {
    c.law =
        v->Choice<ControlLaw>({{"paper", ControlLaw::kPaper}, {"extended", ControlLaw::kExtended}});
  }
  if (const auto v = map.Optional("extended_form")) {
    c.extended_form = v->Choice<ExtendedForm>(
        {{"direct", ExtendedForm::kDirect}, {"composed", ExtendedForm::kComposed}});
  }
}

void ScenarioReader::ReadAdaptation(const YamlNode& node) {
  const YamlNode map = node.Map({"kind", "form", "k0", "reset_period", "reset_times", "forgetting",
                                 "initial_estimate", "alpha", "inverse_symmetry"});
  Scenario::Adaptation& a = scenario_.adaptation;
  if (const auto v = map.Optional("kind")) {
    a.kind = v->Choice<AdaptationKind>(
        {{"none", AdaptationKind::kNone}, {"integrated", AdaptationKind::kIntegrated}});
  }
  if (const auto v = map.Optional("form")) {
    a.form = v->Choice<EstimatorForm>({{"information", EstimatorForm::kInformation},
                                       {"covariance", EstimatorForm::kCovariance},
                                       {"sampled", EstimatorForm::kSampled}});
  }
  if (const auto v = map.Optional("k0")) a.k0 = v->Number(kPositive);
  if (const auto v = map.Optional("reset_period")) a.reset_period = v->Number(kNonNegative);
  if (const auto v = map.Optional("reset_times")) {
    const Eigen::VectorXd times = v->VectorOfAtLeast(0, kPositive);
    a.reset_times.assign(times.data(), times.data() + times.size());
  }
  if (const auto v = map.Optional("forgetting")) a.forgetting = v->Number(kNonNegative);
  if (const auto v = map.Optional("initial_estimate")) {
    a.initial_estimate = v->Choice<InitialEstimate>(
        {{"nominal", InitialEstimate::kNominal}, {"identity", InitialEstimate::kIdentity}});
  }
  if (const auto v = map.Optional("alpha")) a.alpha = v->Number(kPositive);
  if (const auto v = map.Optional("inverse_symmetry")) {
    a.inverse_symmetry = v->Choice<InverseSymmetry>(
        {{"keep_skew", InverseSymmetry::kKeepSkew}, {"symmetrize", InverseSymmetry::kSymmetrize}});
  }
}

void ScenarioReader::ReadIntegrator(const YamlNode& node) {
  const YamlNode map = node.Map(
      {"scheme", "fixed_step", "initial_step", "abs_tol", "rel_tol", "min_step", "max_step"});
  SimulatorConfig& s = scenario_.integrator;
  if (const auto v = map.Optional("scheme")) {
    s.integrator = v->Choice<IntegrationScheme>({{"rk4", IntegrationScheme::kRungeKutta4},
                                                 {"dopri5", IntegrationScheme::kDormandPrince54}});
  }
  if (const auto v = map.Optional("fixed_step")) s.fixed_step = v->Number(kPositive);
  if (const auto v = map.Optional("initial_step")) s.initial_step = v->Number(kPositive);
  if (const auto v = map.Optional("abs_tol")) s.abs_tol = v->Number(kPositive);
  if (const auto v = map.Optional("rel_tol")) s.rel_tol = v->Number(kNonNegative);
  if (const auto v = map.Optional("min_step")) s.min_step = v->Number(kPositive);
  if (const auto v = map.Optional("max_step")) s.max_step = v->Number(kPositive);
  if (s.max_step < s.min_step) throw map.Error("max_step must be >= min_step");
}

void ScenarioReader::ReadLogging(const YamlNode& node) {
  const YamlNode map = node.Map({"period", "signals"});
  if (const auto v = map.Optional("period")) scenario_.logging.period = v->Number(kPositive);
  if (const auto v = map.Optional("signals")) {
    if (v->yaml().IsScalar()) {  // a word for a set of groups
      scenario_.logging.signals = v->Choice<std::vector<std::string>>(
          {{"all", SignalGroupNames()}, {"default", DefaultSignalGroups()}});
      return;
    }
    for (const YamlNode& item : v->Items()) {
      scenario_.logging.signals.push_back(item.Choice(SignalGroupNames()));
    }
  }
}

void ScenarioReader::Resolve(const YamlNode& root) {
  Scenario& s = scenario_;
  if (n() < k()) {
    const YamlNode& at = root.Optional("task").value_or(root);
    throw at.Error("the laws need at least as many joints as the task has rows: the arm has " +
                   std::to_string(n()) + ", the " + TaskKindName(s.task.kind) + " task " +
                   std::to_string(k()));
  }
  const int nbq = robot_->num_q() - n();
  if (s.robot.initial_joints.size() == 0) s.robot.initial_joints = Eigen::VectorXd::Zero(n());
  if (s.robot.initial_base.size() == 0) s.robot.initial_base = robot_->DefaultQ().head(nbq);
  if (s.robot.initial_velocity.size() == 0) {
    s.robot.initial_velocity = Eigen::VectorXd::Zero(robot_->num_v());
  }
  const double gain = OperationalPdLaw::kDefaultGain;
  if (s.controller.kp.size() == 0) s.controller.kp = Eigen::VectorXd::Constant(k(), gain);
  if (s.controller.kv.size() == 0) s.controller.kv = Eigen::VectorXd::Constant(k(), gain);
  if (s.controller.q_rest.size() == 0) s.controller.q_rest = s.robot.initial_joints;
  const DampedLeastSquares dls = s.controller.law == ControlLaw::kPaper
                                     ? DampedLeastSquares::Absolute()
                                     : DampedLeastSquares::Relative();
  if (!s.controller.singular_threshold) s.controller.singular_threshold = dls.threshold;
  if (!s.controller.max_damping) s.controller.max_damping = dls.max_damping;
  if (s.logging.signals.empty()) s.logging.signals = DefaultSignalGroups();
  if (s.integrator.integrator == IntegrationScheme::kRungeKutta4 &&
      s.integrator.fixed_step > s.controller.sample_period) {
    throw root.Error("integrator.fixed_step (" + NumberText(s.integrator.fixed_step) +
                     " s) must be <= controller.sample_period (" +
                     NumberText(s.controller.sample_period) + " s)");
  }
}

}  // namespace iac
