#include "diagrams/scenario/scenario_writer.h"

#include "diagrams/yaml/yaml_writer.h"

namespace iac {

namespace {

const char* LawName(ControlLaw law) { return law == ControlLaw::kPaper ? "paper" : "extended"; }
const char* FormName(ExtendedForm form) {
  return form == ExtendedForm::kDirect ? "direct" : "composed";
}
const char* EstimatorFormName(EstimatorForm form) {
  return form == EstimatorForm::kInformation  ? "information"
         : form == EstimatorForm::kCovariance ? "covariance"
                                              : "sampled";
}

void WritePayloads(YamlWriter& out, const std::vector<Scenario::PayloadSpec>& payloads) {
  out.BeginSequence();
  for (const Scenario::PayloadSpec& p : payloads) {
    out.BeginMap();
    out.Key("name").Value(p.name);
    out.Key("frame").Value(p.frame);
    out.Key("mass").Value(p.mass);
    out.Key("center_of_mass").Vector(p.center_of_mass);
    out.Key("inertia").Matrix3(p.inertia);
    out.Key("position").Vector(p.position);
    out.Key("rpy").Vector(p.rpy);
    if (p.grasp_time) out.Key("grasp_time").Value(*p.grasp_time);
    if (p.release_time) out.Key("release_time").Value(*p.release_time);
    out.EndMap();
  }
  out.EndSequence();
}

void WriteMount(YamlWriter& out, const Scenario::Mount& mount) {
  out.Key("mount").BeginMap();
  out.Key("spacecraft").BeginMap();
  out.Key("mass").Value(mount.mass);
  out.Key("inertia").Matrix3(mount.inertia);
  out.Key("size").Vector(mount.size);
  out.EndMap();
  out.Key("position").Vector(mount.position);
  out.Key("rpy").Vector(mount.rpy);
  out.Key("base").Value(mount.base == BaseKind::kPlanar ? "planar" : "free");
  if (mount.base == BaseKind::kPlanar) out.Key("plane_normal").Vector(mount.plane_normal);
  out.EndMap();
}

void WriteRobot(YamlWriter& out, const Scenario::Robot& robot) {
  out.Key("robot").BeginMap();
  out.Key("urdf").Value(robot.urdf);
  if (!robot.end_effector.empty()) out.Key("end_effector").Value(robot.end_effector);
  if (robot.base_mass || robot.base_inertia) {
    out.Key("base").BeginMap();
    if (robot.base_mass) out.Key("mass").Value(*robot.base_mass);
    if (robot.base_inertia) out.Key("inertia").Matrix3(*robot.base_inertia);
    out.EndMap();
  }
  if (robot.mount) WriteMount(out, *robot.mount);
  if (!robot.packages.empty()) {
    out.Key("packages").BeginMap();
    for (const auto& [name, folder] : robot.packages) out.Key(name).Value(folder);
    out.EndMap();
  }
  out.Key("initial").BeginMap();
  out.Key("joints").Vector(robot.initial_joints);
  out.Key("base").Vector(robot.initial_base);
  out.Key("velocity").Vector(robot.initial_velocity);
  out.EndMap();
  out.EndMap();
}

void WriteTask(YamlWriter& out, const Scenario::Task& task) {
  out.Key("task").BeginMap();
  out.Key("kind").Value(TaskKindName(task.kind));
  if (!task.frame.empty()) out.Key("frame").Value(task.frame);
  out.Key("offset").BeginMap();
  out.Key("position").Vector(task.offset_position);
  out.Key("rpy").Vector(task.offset_rpy);
  out.EndMap();
  out.EndMap();
}

void WriteSegment(YamlWriter& out, const Scenario::Segment& s) {
  using Kind = Scenario::Segment::Kind;
  out.BeginMap();
  out.Key(s.kind == Kind::kLine ? "line" : s.kind == Kind::kArc ? "arc" : "hold").BeginMap();
  if (s.kind == Kind::kLine) {
    if (s.from) out.Key("from").Vector(*s.from);
    out.Key("to").Vector(s.to);
    out.Key("accel").Value(s.accel);
    out.Key("decel").Value(s.decel);
  } else if (s.kind == Kind::kArc) {
    out.Key("center").Vector(s.center);
    out.Key("sweep").Value(s.sweep);
    out.Key("normal").Vector(s.normal);
  }
  out.Key("duration").Value(s.duration);
  if (s.attitude) out.Key("attitude").Vector(*s.attitude);
  out.EndMap();
  out.EndMap();
}

void WritePath(YamlWriter& out, const Scenario::Path& path, TaskKind kind) {
  out.Key("path").BeginMap();
  out.Key("start").Vector(path.start);
  if (kind == TaskKind::kPose) out.Key("start_attitude").Vector(path.start_attitude);
  out.Key("segments").BeginSequence();
  for (const Scenario::Segment& s : path.segments) WriteSegment(out, s);
  out.EndSequence();
  out.Key("obstacles").BeginSequence();
  for (const Scenario::Obstacle& o : path.obstacles) {
    out.BeginMap();
    out.Key("center").Vector(o.center);
    out.Key("radius").Value(o.radius);
    out.EndMap();
  }
  out.EndSequence();
  out.EndMap();
}

void WriteController(YamlWriter& out, const Scenario::Controller& c, PlantEngine plant) {
  out.Key("controller").BeginMap();
  out.Key("law").Value(LawName(c.law));
  out.Key("extended_form").Value(FormName(c.extended_form));
  out.Key("gains").BeginMap();
  out.Key("kp").Vector(c.kp);
  out.Key("kv").Vector(c.kv);
  out.EndMap();
  out.Key("sample_period").Value(c.sample_period);
  out.Key("damping").BeginMap();
  out.Key("singular_threshold").Value(c.singular_threshold.value_or(0.0));
  out.Key("max_damping").Value(c.max_damping.value_or(0.0));
  out.EndMap();
  out.Key("null_space").BeginMap();
  out.Key("kp").Value(c.null_kp);
  out.Key("kv").Value(c.null_kv);
  out.Key("q_rest").Vector(c.q_rest);
  out.EndMap();
  out.Key("model").BeginMap();
  out.Key("payloads");
  WritePayloads(out, c.model_payloads);
  // Written only where it differs from its default, the plant's engine.
  if (c.model_engine.value_or(plant) != plant) {
    out.Key("engine").Value(PlantEngineName(*c.model_engine));
  }
  out.EndMap();
  out.EndMap();
}

void WriteAdaptation(YamlWriter& out, const Scenario::Adaptation& a) {
  out.Key("adaptation").BeginMap();
  out.Key("kind").Value(a.kind == AdaptationKind::kNone ? "none" : "integrated");
  out.Key("form").Value(EstimatorFormName(a.form));
  out.Key("k0").Value(a.k0);
  out.Key("reset_period").Value(a.reset_period);
  if (!a.reset_times.empty()) {
    out.Key("reset_times")
        .Vector(Eigen::Map<const Eigen::VectorXd>(a.reset_times.data(), a.reset_times.size()));
  }
  out.Key("forgetting").Value(a.forgetting);
  out.Key("initial_estimate")
      .Value(a.initial_estimate == InitialEstimate::kNominal ? "nominal" : "identity");
  out.Key("alpha").Value(a.alpha);
  out.Key("inverse_symmetry")
      .Value(a.inverse_symmetry == InverseSymmetry::kKeepSkew ? "keep_skew" : "symmetrize");
  out.EndMap();
}

void WriteSimulation(YamlWriter& out, const Scenario& s) {
  out.Key("plant").BeginMap().Key("engine").Value(PlantEngineName(s.plant)).EndMap();
  const SimulatorConfig& i = s.integrator;
  out.Key("integrator").BeginMap();
  out.Key("scheme").Value(i.integrator == IntegrationScheme::kRungeKutta4 ? "rk4" : "dopri5");
  out.Key("fixed_step").Value(i.fixed_step);
  out.Key("initial_step").Value(i.initial_step);
  out.Key("abs_tol").Value(i.abs_tol);
  out.Key("rel_tol").Value(i.rel_tol);
  out.Key("min_step").Value(i.min_step);
  out.Key("max_step").Value(i.max_step);
  out.EndMap();
  out.Key("duration").Value(s.duration);
  out.Key("logging").BeginMap();
  out.Key("period").Value(s.logging.period);
  out.Key("signals").BeginSequence();
  for (const std::string& group : s.logging.signals) out.Value(group);
  out.EndSequence();
  out.EndMap();
  out.Key("divergence").BeginMap();
  out.Key("error").Value(s.divergence.error);
  out.Key("torque").Value(s.divergence.torque);
  out.EndMap();
}

}  // namespace

std::string WriteScenarioYaml(const Scenario& scenario) {
  YamlWriter out;
  out.BeginMap();
  out.Key("name").Value(scenario.name);
  out.Key("description").Value(scenario.description);
  WriteRobot(out, scenario.robot);
  out.Key("payloads");
  WritePayloads(out, scenario.payloads);
  WriteTask(out, scenario.task);
  WritePath(out, scenario.path, scenario.task.kind);
  WriteController(out, scenario.controller, scenario.plant);
  WriteAdaptation(out, scenario.adaptation);
  WriteSimulation(out, scenario);
  out.EndMap();
  return out.Text();
}

}  // namespace iac
