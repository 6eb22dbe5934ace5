#pragma once

#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/subcommand.h"
#include "diagrams/animation/animation_page.h"
#include "diagrams/animation/animation_scene.h"
#include "diagrams/scenario/scenario_setup.h"

namespace iac::cli {

/// Mesh package folders by name, from repeated `--package-path NAME=DIR`.
using PackagePaths = std::map<std::string, std::string>;

/// Reads `--package-path` values (NAME=DIR); throws UsageError naming a malformed one.
PackagePaths ParsePackagePaths(const std::vector<std::string>& values);

/// Prints the scene's warnings (a mesh not drawn, ...) on stderr, each after `who: `.
void PrintSceneWarnings(const AnimationScene& scene, const std::string& who);

/// DIR/NAME.html, where an animation of the run DIR/NAME.csv goes by default.
std::string AnimationPathFor(const std::string& csv_path);

/// The animation player with its installed files (AnimationPage::DefaultPlayerDir(),
/// Debian's libjs-three); throws std::runtime_error naming a missing file.
AnimationPage MakeAnimationPage();

/// Writes the animation of the run of `scenario` just written to `csv_path`
/// (RunAnimation::FromLog with the scenario's robot, ScenarioRobot: nothing is read but the
/// CSV) to `html_path` with `page`. Throws UsageError naming the file and what is wrong with
/// the run's CSV; std::runtime_error if the page cannot be written.
void WriteRunAnimation(const AnimationPage& page, const Scenario& scenario,
                       const std::string& csv_path, const std::string& html_path,
                       const PathPolicy& policy, const PackagePaths& packages = {});

/// `iac animate DIR/NAME.csv [-o HTML]`: writes the run's animation, one self-contained HTML
/// file (default AnimationPathFor(csv_path)), and prints its path and size on stdout.
/// Returns the exit code 0; throws as WriteRunAnimation and MakeAnimationPage.
int AnimateRun(const std::string& csv_path, const std::string& html_path, const PathPolicy& policy,
               const PackagePaths& packages = {});

/// How many files a command wrote, and how many it failed to write.
struct WrittenFiles {
  int written = 0;
  int failed = 0;
};

/// For `iac plot DIR`: the animation DIR/NAME.html and its still DIR/stills/NAME.svg
/// (AnimationStill at the first release, else at the end) of every run DIR/NAME.csv that has
/// its NAME.scenario.yaml, and DIR/index.html linking them. Notes every run it skips, and
/// why, on stderr; without the player's files (libjs-three) it notes that and writes
/// nothing. Counts the animations written and the runs that failed.
WrittenFiles AnimateDirectory(const std::string& dir, const PackagePaths& packages = {});

/// The frame of `scene` an index shows: the last at or before the first marker whose name
/// starts with "release", else the last frame.
size_t StillFrame(const AnimationScene& scene);

/// `iac animate DIR/NAME.csv [-o HTML] [--allow-any-path]`: AnimateRun.
Subcommand AddAnimateCommand(CLI::App& iac);

}  // namespace iac::cli
