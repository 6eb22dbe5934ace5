#include "diagrams/animation/animation_json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "framework/number_text.h"

namespace iac {
namespace {

using Scene = AnimationScene;

/// Appends `value` rounded to a multiple of 10^-decimals: the division by an exact power
/// of ten makes the double the nearest one to the short decimal, so NumberText prints it.
void AppendRounded(std::string& out, double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  const double rounded = std::round(value * scale) / scale;
  AppendNumber(out, rounded == 0 ? 0.0 : rounded);  // no "-0"
}

/// Appends `value` to `digits` significant digits.
void AppendSignificant(std::string& out, double value, int digits) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
  AppendNumber(out, std::strtod(buffer, nullptr));
}

constexpr int kPlaceDecimals = 4;  // positions (m) and quaternion components
constexpr int kTimeDecimals = 6;   // s

void AppendArray(std::string& out, const double* values, size_t count) {
  out += '[';
  for (size_t i = 0; i < count; ++i) {
    if (i > 0) out += ',';
    AppendRounded(out, values[i], kPlaceDecimals);
  }
  out += ']';
}

const char* KindName(Scene::ShapeKind kind) {
  switch (kind) {
    case Scene::ShapeKind::kBox:
      return "box";
    case Scene::ShapeKind::kCylinder:
      return "cylinder";
    case Scene::ShapeKind::kSphere:
      return "sphere";
    case Scene::ShapeKind::kMesh:
      return "mesh";
    default:
      return "capsule";
  }
}

void AppendShape(std::string& out, const Scene::Shape& shape) {
  out += "{\"kind\":\"";
  out += KindName(shape.kind);
  out += "\",\"size\":";
  AppendArray(out, shape.size.data(), 3);
  if (shape.kind == Scene::ShapeKind::kMesh) {  // base64 and a format name: no escaping
    out += ",\"format\":\"" + shape.mesh_format + "\",\"data\":\"" + shape.mesh_base64 + "\"";
  }
  out += ",\"p\":";
  AppendArray(out, shape.offset.position.data(), 3);
  out += ",\"q\":";
  AppendArray(out, shape.offset.rotation.data(), 4);
  out += ",\"colour\":" + AnimationJson::Quote(shape.colour) + "}";
}

void AppendBodies(std::string& out, const Scene& scene) {
  out += "\"bodies\":[";
  for (size_t i = 0; i < scene.bodies.size(); ++i) {
    const Scene::Body& body = scene.bodies[i];
    out += (i > 0 ? ",{\"name\":" : "{\"name\":") + AnimationJson::Quote(body.name);
    out += ",\"shapes\":[";
    for (size_t s = 0; s < body.shapes.size(); ++s) {
      if (s > 0) out += ',';
      AppendShape(out, body.shapes[s]);
    }
    out += "]}";
  }
  out += ']';
}

/// Appends "key":[ item(frame) for each kept frame ].
template <typename AppendItem>
void AppendPerFrame(std::string& out, const char* key, const Scene& scene,
                    const std::vector<size_t>& kept, AppendItem append_item) {
  out += ",\"";
  out += key;
  out += "\":[";
  for (size_t j = 0; j < kept.size(); ++j) {
    if (j > 0) out += ',';
    append_item(scene.frames[kept[j]]);
  }
  out += ']';
}

void AppendPoses(std::string& out, const Scene::Frame& frame) {
  out += '[';
  for (size_t i = 0; i < frame.poses.size(); ++i) {
    const Scene::Pose& pose = frame.poses[i];
    for (int c = 0; c < 7; ++c) {
      if (i + c > 0) out += ',';
      AppendRounded(out, c < 3 ? pose.position[c] : pose.rotation[c - 3], kPlaceDecimals);
    }
  }
  out += ']';
}

void AppendFrames(std::string& out, const Scene& scene, const std::vector<size_t>& kept) {
  AppendPerFrame(out, "t", scene, kept,
                 [&](const Scene::Frame& f) { AppendRounded(out, f.t, kTimeDecimals); });
  AppendPerFrame(out, "poses", scene, kept, [&](const Scene::Frame& f) { AppendPoses(out, f); });
  AppendPerFrame(out, "visible", scene, kept, [&](const Scene::Frame& f) {
    out += '"';
    for (bool shown : f.visible) out += shown ? '1' : '0';
    out += '"';
  });
  AppendPerFrame(out, "ee", scene, kept,
                 [&](const Scene::Frame& f) { AppendArray(out, f.end_effector.data(), 3); });
  AppendPerFrame(out, "desired", scene, kept,
                 [&](const Scene::Frame& f) { AppendArray(out, f.desired.data(), 3); });
  AppendPerFrame(out, "error", scene, kept,
                 [&](const Scene::Frame& f) { AppendSignificant(out, f.tracking_error, 4); });
}

void AppendExtras(std::string& out, const Scene& scene) {
  out += ",\"obstacles\":[";
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    out += i > 0 ? ",{\"c\":" : "{\"c\":";
    AppendArray(out, scene.obstacles[i].centre.data(), 3);
    out += ",\"r\":";
    AppendRounded(out, scene.obstacles[i].radius, kPlaceDecimals);
    out += '}';
  }
  out += "],\"markers\":[";
  for (size_t i = 0; i < scene.markers.size(); ++i) {
    out += (i > 0 ? ",{\"name\":" : "{\"name\":") + AnimationJson::Quote(scene.markers[i].name);
    out += ",\"t\":";
    AppendRounded(out, scene.markers[i].t, kTimeDecimals);
    out += '}';
  }
  out += ']';
}

}  // namespace

std::vector<size_t> AnimationJson::KeptFrames(const AnimationScene& scene,
                                              double max_frame_rate_hz) {
  const size_t n = scene.frames.size();
  std::vector<size_t> kept;
  if (n == 0) return kept;
  // A frame 1e-9 of a period early still counts, so 1 ms logs at 50 Hz keep every 20th.
  const double period = max_frame_rate_hz > 0 ? (1 - 1e-9) / max_frame_rate_hz : 0;
  kept.push_back(0);
  double last_t = scene.frames[0].t;
  for (size_t k = 1; k < n; ++k) {
    const bool change = scene.frames[k].visible != scene.frames[k - 1].visible;
    if (change && kept.back() != k - 1) kept.push_back(k - 1);
    if (change || k == n - 1 || scene.frames[k].t - last_t >= period) {
      kept.push_back(k);
      last_t = scene.frames[k].t;
    }
  }
  return kept;
}

std::string AnimationJson::Write(const AnimationScene& scene, double max_frame_rate_hz) {
  scene.Validate();
  const std::vector<size_t> kept = KeptFrames(scene, max_frame_rate_hz);
  std::string out = "{\"title\":" + Quote(scene.title);
  out += scene.planar ? ",\"planar\":true" : ",\"planar\":false";
  out += ",\"frames_in_run\":" + std::to_string(scene.frames.size()) + ',';
  AppendBodies(out, scene);
  AppendFrames(out, scene, kept);
  AppendExtras(out, scene);
  out += '}';
  return out;
}

std::string AnimationJson::Quote(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == '<' || c == '>' || c == '&') {
      char escape[8];
      std::snprintf(escape, sizeof(escape), "\\u%04x", c);
      out += escape;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

}  // namespace iac
