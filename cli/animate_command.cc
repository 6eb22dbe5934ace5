#include "cli/animate_command.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "cli/usage_error.h"
#include "diagrams/animation/animation_index.h"
#include "diagrams/animation/animation_still.h"
#include "diagrams/animation/run_animation.h"
#include "diagrams/run/log_table.h"

namespace iac::cli {
namespace {

namespace fs = std::filesystem;

AnimationScene LoadRunAnimation(const std::string& csv_path, const PathPolicy& policy,
                                const PackagePaths& packages) {
  return ReadInput([&] { return RunAnimation::Read(csv_path, policy, packages); });
}

/// The runs of `dir` that have a CSV and a scenario beside it, sorted by name.
std::vector<fs::path> RunsIn(const fs::path& dir) {
  std::vector<fs::path> runs;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    const fs::path& path = entry.path();
    if (path.extension() != ".csv" || !entry.is_regular_file()) continue;
    if (fs::exists(RunAnimation::ScenarioPathFor(path.string()))) {
      runs.push_back(path);
    } else {
      std::cerr << "iac plot: no animation of " << path.string() << ": no "
                << RunAnimation::ScenarioPathFor(path.string()) << " beside it\n";
    }
  }
  std::sort(runs.begin(), runs.end());
  return runs;
}

}  // namespace

std::string AnimationPathFor(const std::string& csv_path) {
  return fs::path(csv_path).replace_extension(".html").string();
}

AnimationPage MakeAnimationPage() {
  AnimationPage::Options options;
  options.player_dir = AnimationPage::DefaultPlayerDir();
  return AnimationPage(options);
}

PackagePaths ParsePackagePaths(const std::vector<std::string>& values) {
  PackagePaths packages;
  for (const std::string& value : values) {
    const std::size_t equals = value.find('=');
    if (equals == 0 || equals == std::string::npos || equals + 1 == value.size()) {
      throw UsageError("--package-path: expected NAME=DIR, got '" + value + "'");
    }
    packages[value.substr(0, equals)] = value.substr(equals + 1);
  }
  return packages;
}

void PrintSceneWarnings(const AnimationScene& scene, const std::string& who) {
  for (const std::string& warning : scene.warnings) std::cerr << who << ": " << warning << "\n";
}

void WriteRunAnimation(const AnimationPage& page, const Scenario& scenario,
                       const std::string& csv_path, const std::string& html_path,
                       const PathPolicy& policy, const PackagePaths& packages) {
  const AnimationScene scene = ReadInput([&] {
    try {
      const MeshFolders meshes = RunAnimation::MeshFoldersOf(scenario, policy, packages);
      return RunAnimation::FromLog(scenario, *ScenarioRobot(scenario, policy),
                                   LogTable::ReadCsv(csv_path), csv_path, &meshes);
    } catch (const std::runtime_error& e) {  // LogTable's, which names the file and line
      throw std::invalid_argument(e.what());
    }
  });
  PrintSceneWarnings(scene, scenario.name);
  page.Write(scene, html_path);
}

int AnimateRun(const std::string& csv_path, const std::string& html_path, const PathPolicy& policy,
               const PackagePaths& packages) {
  const std::string output = html_path.empty() ? AnimationPathFor(csv_path) : html_path;
  const AnimationScene scene = LoadRunAnimation(csv_path, policy, packages);
  PrintSceneWarnings(scene, "iac animate");
  MakeAnimationPage().Write(scene, output);
  std::cout << output << ": " << scene.frames.size() << " frames of " << scene.frames.back().t
            << " s, " << fs::file_size(output) << " bytes\n";
  return 0;
}

size_t StillFrame(const AnimationScene& scene) {
  for (const AnimationScene::Marker& marker : scene.markers) {
    if (marker.name.rfind("release", 0) != 0) continue;
    size_t k = 0;
    while (k + 1 < scene.frames.size() && scene.frames[k + 1].t <= marker.t) ++k;
    return k;
  }
  return scene.frames.size() - 1;
}

WrittenFiles AnimateDirectory(const std::string& dir, const PackagePaths& packages) {
  std::optional<AnimationPage> page;
  try {
    page.emplace(MakeAnimationPage());
  } catch (const std::runtime_error& e) {
    std::cerr << "iac plot: no animations: " << e.what() << "\n";
    return {};
  }
  const fs::path stills = fs::path(dir) / "stills";
  fs::create_directories(stills);
  const AnimationStill still;
  std::vector<AnimationIndex::Entry> entries;
  WrittenFiles files;
  for (const fs::path& csv : RunsIn(dir)) {
    const std::string name = csv.stem().string();
    try {
      const AnimationScene scene = LoadRunAnimation(csv.string(), PathPolicy{}, packages);
      PrintSceneWarnings(scene, "iac plot");
      page->Write(scene, AnimationPathFor(csv.string()));
      still.Write(scene, StillFrame(scene), (stills / (name + ".svg")).string());
      entries.push_back({scene.title, name + ".html", "stills/" + name + ".svg"});
      ++files.written;
    } catch (const std::exception& e) {
      std::cerr << "iac plot: no animation of " << csv.string() << ": " << e.what() << "\n";
      ++files.failed;
    }
  }
  const fs::path index = fs::path(dir) / "index.html";
  AnimationIndex::Write("Animations of " + dir, entries, index.string());
  std::cerr << "iac plot: wrote " << entries.size() << " animations and " << index.string() << "\n";
  return files;
}

namespace {

struct AnimateArguments {
  std::string csv, output;
  bool allow_any_path = false;
  std::vector<std::string> package_paths;
};

}  // namespace

Subcommand AddAnimateCommand(CLI::App& iac) {
  auto* animate = iac.add_subcommand(
      "animate", "write a run's 3-D animation: one self-contained HTML file (three.js)");
  auto arguments = std::make_shared<AnimateArguments>();
  animate->add_option("CSV", arguments->csv, "a run's DIR/NAME.csv (NAME.scenario.yaml beside it)")
      ->required();
  animate->add_option("-o,--output", arguments->output, "the HTML file (default: DIR/NAME.html)");
  animate->add_flag("--allow-any-path", arguments->allow_any_path,
                    "let the scenario's robot.urdf point outside its folder");
  animate->add_option("--package-path", arguments->package_paths,
                      "NAME=DIR: the folder of the URDF's package://NAME/ meshes (repeatable)");
  return {animate, [arguments] {
            return AnimateRun(arguments->csv, arguments->output,
                              PathPolicy{arguments->allow_any_path},
                              ParsePackagePaths(arguments->package_paths));
          }};
}

}  // namespace iac::cli
