#pragma once

// A tiny scenario schema written on YamlNode the way a real one would be, for the tests of
// YamlNode and YamlOverrides.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "diagrams/yaml/bounds.h"
#include "diagrams/yaml/yaml_node.h"

namespace iac::example {

enum class Law { kPaper, kExtended };

struct Controller {
  Law law = Law::kPaper;
  Eigen::VectorXd kp, kv;
  double sample_period = 1e-3;
};

struct Payload {
  double mass = 0.0;
  Eigen::VectorXd position = Eigen::VectorXd::Zero(3);
};

struct Scenario {
  std::string name = "unnamed";
  double duration = 10.0;
  int steps = 1;
  bool adapt = false;
  Controller controller;
  double spacecraft_mass = 500.0;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();
  std::vector<Payload> payloads;
};

inline Controller ReadController(const YamlNode& node) {
  const YamlNode map = node.Map({"law", "gains", "sample_period"});
  Controller c;
  c.law = map.Required("law").Choice<Law>({{"paper", Law::kPaper}, {"extended", Law::kExtended}});
  const YamlNode gains = map.Required("gains").Map({"kp", "kv"});
  c.kp = gains.Required("kp").Vector(2, Bounds::Above(0));
  c.kv = gains.Required("kv").Vector(2, Bounds::Above(0));
  if (const auto period = map.Optional("sample_period")) {
    c.sample_period = period->Number(Bounds::Above(0));
  }
  return c;
}

inline Payload ReadPayload(const YamlNode& node) {
  const YamlNode map = node.Map({"mass", "position"});
  Payload p;
  p.mass = map.Required("mass").Number(Bounds::AtLeast(0));
  if (const auto position = map.Optional("position")) p.position = position->Vector(3);
  return p;
}

/// Keys are read in the order of the Map() call; the first mistake throws.
inline Scenario ReadScenario(const YamlNode& root) {
  const YamlNode map =
      root.Map({"name", "duration", "steps", "adapt", "controller", "spacecraft", "payloads"});
  Scenario s;
  if (const auto name = map.Optional("name")) s.name = name->String();
  if (const auto duration = map.Optional("duration"))
    s.duration = duration->Number(Bounds::Above(0));
  if (const auto steps = map.Optional("steps")) s.steps = steps->Integer(Bounds::AtLeast(1));
  if (const auto adapt = map.Optional("adapt")) s.adapt = adapt->Bool();
  s.controller = ReadController(map.Required("controller"));
  if (const auto spacecraft = map.Optional("spacecraft")) {
    const YamlNode craft = spacecraft->Map({"mass", "inertia"});
    s.spacecraft_mass = craft.Required("mass").Number(Bounds::Above(0));
    if (const auto inertia = craft.Optional("inertia")) s.inertia = inertia->Matrix3();
  }
  if (const auto payloads = map.Optional("payloads")) {
    for (const YamlNode& item : payloads->Items(1)) s.payloads.push_back(ReadPayload(item));
  }
  return s;
}

/// Parses `text` as the file "test.yaml" and reads it.
inline Scenario ReadScenarioText(const std::string& text) {
  return ReadScenario(YamlNode(YamlNode::ParseText(text, "test.yaml"), "test.yaml"));
}

/// The smallest valid controller, three lines.
inline const std::string kController =
    "controller:\n"
    "  law: paper\n"
    "  gains: {kp: [4, 4], kv: [4, 4]}\n";

}  // namespace iac::example
