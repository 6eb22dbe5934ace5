#include "diagrams/animation/animation_page.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "diagrams/animation/animation_json.h"
#include "diagrams/animation/markup_text.h"
#include "framework/data_folder.h"

namespace iac {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("AnimationPage: cannot read " + what + " '" + path.string() + "'" +
                             (fs::exists(path) ? "" : " (no such file)"));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// True if `text` contains `tag` ("</script") in any letter case.
bool ContainsTag(const std::string& text, const std::string& tag) {
  auto same = [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) ==
           std::tolower(static_cast<unsigned char>(b));
  };
  return std::search(text.begin(), text.end(), tag.begin(), tag.end(), same) != text.end();
}

/// The text of an inlined file, which must not close its own element early.
std::string ReadInlined(const fs::path& path, const std::string& what, const std::string& tag) {
  std::string text = ReadText(path, what);
  if (ContainsTag(text, tag)) {
    throw std::runtime_error("AnimationPage: " + what + " '" + path.string() + "' contains " + tag +
                             " and cannot be inlined");
  }
  return text;
}

/// `page` with every {{name}} replaced by values.at(name) in one pass (an inlined value is
/// never scanned again); throws on an unknown name or a value the template never uses.
std::string Fill(const std::string& page, const std::map<std::string, const std::string*>& values) {
  std::string out;
  std::map<std::string, int> uses;
  size_t at = 0;
  while (true) {
    const size_t open = page.find("{{", at);
    if (open == std::string::npos) break;
    const size_t close = page.find("}}", open);
    if (close == std::string::npos)
      throw std::runtime_error("AnimationPage: player.html has a {{ without }}");
    const std::string name = page.substr(open + 2, close - open - 2);
    auto value = values.find(name);
    if (value == values.end())
      throw std::runtime_error("AnimationPage: player.html has an unknown placeholder {{" + name +
                               "}}");
    out.append(page, at, open - at);
    out += *value->second;
    ++uses[name];
    at = close + 2;
  }
  out.append(page, at, std::string::npos);
  for (const auto& [name, value] : values) {
    if (uses[name] != 1)
      throw std::runtime_error("AnimationPage: player.html must use {{" + name +
                               "}} once, uses it " + std::to_string(uses[name]) + " times");
  }
  return out;
}

}  // namespace

AnimationPage::AnimationPage(Options options) : options_(std::move(options)) {
  const fs::path player = options_.player_dir, three = options_.three_dir;
  template_ = ReadText(player / "player.html", "the player's template");
  error_guard_js_ = ReadInlined(player / "error_guard.js", "the player's script", "</script");
  player_js_ = ReadInlined(player / "player.js", "the player's script", "</script");
  player_css_ = ReadInlined(player / "player.css", "the player's style sheet", "</style");
  three_js_ = ReadInlined(three / "three.min.js", "three.js (Debian's libjs-three)", "</script");
  orbit_controls_js_ = ReadInlined(three / "examples/js/controls/OrbitControls.js",
                                   "three.js's OrbitControls (Debian's libjs-three)", "</script");
  for (const char* loader : {"STLLoader.js", "OBJLoader.js", "ColladaLoader.js"}) {
    mesh_loaders_js_ +=
        ReadInlined(three / "examples/js/loaders" / loader,
                    std::string("three.js's ") + loader + " (Debian's libjs-three)", "</script") +
        "\n";
  }
}

std::string AnimationPage::Html(const AnimationScene& scene) const {
  const std::string json = AnimationJson::Write(scene, options_.max_frame_rate_hz);
  const std::string title = MarkupText(scene.title);
  // The mesh loaders only where a mesh is drawn: a page without stays as small as before.
  bool meshes = false;
  for (const AnimationScene::Body& body : scene.bodies) {
    for (const AnimationScene::Shape& shape : body.shapes) {
      meshes = meshes || shape.kind == AnimationScene::ShapeKind::kMesh;
    }
  }
  const std::string none;
  return Fill(template_, {{"title", &title},
                          {"error_guard.js", &error_guard_js_},
                          {"player.css", &player_css_},
                          {"three.min.js", &three_js_},
                          {"OrbitControls.js", &orbit_controls_js_},
                          {"mesh_loaders.js", meshes ? &mesh_loaders_js_ : &none},
                          {"scene.json", &json},
                          {"player.js", &player_js_}});
}

void AnimationPage::Write(const AnimationScene& scene, const std::string& path) const {
  const std::string html = Html(scene);
  std::ofstream out(path, std::ios::binary);
  out << html;
  out.close();
  if (!out) throw std::runtime_error("AnimationPage: cannot write '" + path + "'");
}

std::string AnimationPage::DefaultPlayerDir() {
  return DataFolder("IAC_ANIMATE_DIR", "animate", "player.html", IAC_ANIMATE_DIR);
}

}  // namespace iac
