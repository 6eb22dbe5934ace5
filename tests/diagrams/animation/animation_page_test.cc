#include "diagrams/animation/animation_page.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagrams/animation/animation_json.h"
#include "tests/diagrams/animation/animation_test_scene.h"
#include "tests/diagrams/json_reader.h"
#include "tests/file_text.h"

namespace iac {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kPlayerDir = fs::path(IAC_SOURCE_DIR) / "scripts" / "animate";
const fs::path kThreeDir = "/usr/share/javascript/three";

AnimationPage::Options PlayerOptions() {
  AnimationPage::Options options;
  options.player_dir = kPlayerDir.string();
  options.three_dir = kThreeDir.string();
  return options;
}

/// The message of the std::runtime_error that constructing a page with `options` throws.
std::string ConstructionError(const AnimationPage::Options& options) {
  try {
    AnimationPage page(options);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

class AnimationPageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kThreeDir / "three.min.js")) GTEST_SKIP() << "needs Debian's libjs-three";
  }
};

TEST_F(AnimationPageTest, InlinesEveryScriptAndTheStyleSheet) {
  const std::string html = AnimationPage(PlayerOptions()).Html(TestScene(11, 0.1));
  for (const fs::path& file :
       {kThreeDir / "three.min.js", kThreeDir / "examples/js/controls/OrbitControls.js",
        kPlayerDir / "player.js", kPlayerDir / "error_guard.js", kPlayerDir / "player.css"}) {
    const std::string text = testing::FileText(file);
    ASSERT_GT(text.size(), 100u) << file;
    EXPECT_NE(html.find(text), std::string::npos) << file << " is not inlined";
  }
  EXPECT_EQ(html.find("{{"), std::string::npos) << "a placeholder is left";
  EXPECT_THAT(html, HasSubstr("<title>test scene</title>"));
}

TEST_F(AnimationPageTest, RefersToNoOtherFile) {
  std::string html = AnimationPage(PlayerOptions()).Html(TestScene(11, 0.1));
  // three.js names XML namespaces ("http://www.w3.org/...") and its authors' sites in
  // comments; everything else in the page must name no address at all.
  for (const fs::path& file :
       {kThreeDir / "three.min.js", kThreeDir / "examples/js/controls/OrbitControls.js"}) {
    const std::string text = testing::FileText(file);
    html.erase(html.find(text), text.size());
  }
  for (const char* reference : {"src=", "href=", "http:", "https:", "file:", "url(", "@import"})
    EXPECT_EQ(html.find(reference), std::string::npos) << reference;
  EXPECT_EQ(html.find("<link"), std::string::npos);
}

TEST_F(AnimationPageTest, CarriesTheSceneJsonThatParsesBack) {
  const AnimationScene scene = TestScene(11, 0.1);
  const std::string html = AnimationPage(PlayerOptions()).Html(scene);
  const std::string open = "<script type=\"application/json\" id=\"scene\">";
  const size_t begin = html.find(open) + open.size(), end = html.find("</script>", begin);
  ASSERT_NE(html.find(open), std::string::npos);
  const std::string json = html.substr(begin, end - begin);
  EXPECT_EQ(json, AnimationJson::Write(scene, PlayerOptions().max_frame_rate_hz));
  EXPECT_EQ(JsonReader::Parse(json)["t"].items.size(), 11u);
}

TEST_F(AnimationPageTest, EscapesTheTitle) {
  AnimationScene scene = TestScene(2, 0.1);
  scene.title = "a </script> & <b>";
  const std::string html = AnimationPage(PlayerOptions()).Html(scene);
  EXPECT_THAT(html, HasSubstr("<title>a &lt;/script&gt; &amp; &lt;b&gt;</title>"));
  EXPECT_EQ(html.find("a </script>"), std::string::npos);
}

TEST_F(AnimationPageTest, NamesAMissingFile) {
  AnimationPage::Options options = PlayerOptions();
  options.three_dir = "/no/such/three";
  EXPECT_THAT(ConstructionError(options),
              HasSubstr("cannot read three.js (Debian's libjs-three) '/no/such/three/three.min.js' "
                        "(no such file)"));
  options = PlayerOptions();
  options.player_dir = "/no/such/player";
  EXPECT_THAT(ConstructionError(options), HasSubstr("'/no/such/player/player.html'"));
}

/// A copy of the player's files in a fresh folder, for breaking one of them.
fs::path CopyOfPlayer(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* file : {"player.html", "player.js", "player.css", "error_guard.js"})
    fs::copy_file(kPlayerDir / file, dir / file);
  return dir;
}

TEST_F(AnimationPageTest, RejectsAScriptThatWouldCloseItsElement) {
  AnimationPage::Options options = PlayerOptions();
  options.player_dir = CopyOfPlayer("closing_player").string();
  std::ofstream(fs::path(options.player_dir) / "player.js", std::ios::app) << "// </SCRIPT>\n";
  EXPECT_THAT(ConstructionError(options), HasSubstr("player.js' contains </script"));
}

TEST_F(AnimationPageTest, RejectsAnUnknownOrMissingPlaceholder) {
  AnimationPage::Options options = PlayerOptions();
  options.player_dir = CopyOfPlayer("unknown_placeholder").string();
  std::ofstream(fs::path(options.player_dir) / "player.html", std::ios::app) << "{{nothing}}";
  EXPECT_THAT(
      [&] { AnimationPage(options).Html(TestScene(2, 0.1)); },
      ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("unknown placeholder {{nothing}}")));
  std::ofstream(fs::path(options.player_dir) / "player.html") << "<html>{{title}}</html>";
  EXPECT_THAT([&] { AnimationPage(options).Html(TestScene(2, 0.1)); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("must use {{OrbitControls.js}} once, uses it 0 times")));
}

TEST_F(AnimationPageTest, ValidatesTheScene) {
  AnimationScene scene = TestScene(3, 0.1);
  scene.frames[2].t = 0;
  EXPECT_THROW(AnimationPage(PlayerOptions()).Html(scene), std::invalid_argument);
}

TEST_F(AnimationPageTest, TenSecondsLoggedEveryMillisecondStaySmall) {
  const AnimationScene scene = TestScene(10001, 1e-3);
  const std::string json = AnimationJson::Write(scene, PlayerOptions().max_frame_rate_hz);
  const std::string html = AnimationPage(PlayerOptions()).Html(scene);
  const size_t libraries = testing::FileText(kThreeDir / "three.min.js").size();
  EXPECT_LT(json.size(), 150'000u);  // 590 frames of 2 bodies
  EXPECT_LT(html.size(), libraries + 250'000u);
  EXPECT_EQ(JsonReader::Parse(json)["t"].items.size(), 590u);
}

TEST(AnimationPageDefaultsTest, FindsThePlayerInThisSourceTree) {
  EXPECT_TRUE(fs::exists(fs::path(AnimationPage::DefaultPlayerDir()) / "player.html"))
      << AnimationPage::DefaultPlayerDir();
}

}  // namespace
}  // namespace iac
