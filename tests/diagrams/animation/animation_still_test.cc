#include "diagrams/animation/animation_still.h"

#include <regex>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/diagrams/animation/animation_test_scene.h"

namespace iac {
namespace {

using ::testing::HasSubstr;

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

/// The value of the first `attribute` of the first element starting with `element`.
double Attribute(const std::string& svg, const std::string& element, const std::string& attribute) {
  const size_t at = svg.find(element);
  if (at == std::string::npos) throw std::runtime_error("no " + element);
  const std::string tag = svg.substr(at, svg.find('>', at) - at);
  std::smatch match;
  if (!std::regex_search(tag, match, std::regex(" " + attribute + "=\"([^\"]*)\"")))
    throw std::runtime_error("no " + attribute + " in " + element);
  return std::stod(match[1]);
}

TEST(AnimationStillTest, DrawsEveryPartOfTheFrame) {
  const std::string svg = AnimationStill(640, 480).Svg(TestScene(11, 0.1), 5);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" height=\"480\"", 0),
            0u);
  EXPECT_THAT(svg, HasSubstr("<title>test scene</title>"));
  EXPECT_EQ(Count(svg, "<g class=\"shape\" data-body=\"base\""), 1);
  EXPECT_EQ(Count(svg, "<g class=\"shape\" data-body=\"link\""), 1);
  EXPECT_EQ(Count(svg, "<polygon"), 2);  // the base's top face (seen from above), the link
  for (const char* part :
       {"<polyline class=\"desired\"", "<polyline class=\"flown\"", "<circle class=\"obstacle\"",
        "<circle class=\"end-effector\"", "<text class=\"title\"", "<text class=\"time\""})
    EXPECT_EQ(Count(svg, part), 1) << part;
  EXPECT_EQ(Count(svg, "<line class=\"axis\""), 2);  // x and y; z is seen end-on
  EXPECT_THAT(svg, HasSubstr(">t = 0.5 s</text>"));
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

TEST(AnimationStillTest, ShortensALongTitleBeforeTheTime) {
  AnimationScene scene = TestScene(3, 0.1);
  scene.title = std::string(54, 'a') + "\xc3\xa9" + std::string(30, 'b');  // an é at 54
  const std::string svg = AnimationStill(640, 480).Svg(scene, 0);
  // (640 - 2 * 16 - 110) / 8.5 = 58 bytes: 55 and "...", but not half of the é.
  EXPECT_THAT(svg, HasSubstr(">" + std::string(54, 'a') + "...</text>"));
  EXPECT_THAT(svg, HasSubstr("<title>" + scene.title + "</title>"));  // the whole one
  scene.title = std::string(69, 'a') + "\xc3\xa9";
  const std::string narrow = AnimationStill(300, 200).Svg(scene, 0);
  // (300 - 142) / 8.5 = 18 characters: 15 and "...".
  EXPECT_THAT(narrow, HasSubstr(">" + std::string(15, 'a') + "...</text>"));
}

TEST(AnimationStillTest, PlanarRunsAreSeenFromAbove) {
  // At t = 1 s the end effector (2.5, 0.1) is straight below the obstacle's centre
  // (2.5, 1) in the plane: same picture x, larger picture y (y points down in SVG).
  const std::string svg = AnimationStill().Svg(TestScene(11, 0.1), 10);
  const double ee_x = Attribute(svg, "<circle class=\"end-effector\"", "cx");
  const double ee_y = Attribute(svg, "<circle class=\"end-effector\"", "cy");
  const double obstacle_x = Attribute(svg, "<circle class=\"obstacle\"", "cx");
  const double obstacle_y = Attribute(svg, "<circle class=\"obstacle\"", "cy");
  EXPECT_NEAR(ee_x, obstacle_x, 0.01);
  EXPECT_GT(ee_y, obstacle_y);
  EXPECT_GT(Attribute(svg, "<circle class=\"obstacle\"", "r"), 5);
}

TEST(AnimationStillTest, LeavesOutHiddenBodies) {
  AnimationScene scene = TestScene(3, 0.1);
  scene.frames[1].visible[1] = false;
  EXPECT_EQ(Count(AnimationStill().Svg(scene, 1), "data-body=\"link\""), 0);
  EXPECT_EQ(Count(AnimationStill().Svg(scene, 2), "data-body=\"link\""), 1);
}

TEST(AnimationStillTest, ShowsTheFacesOfABoxSeenObliquely) {
  AnimationScene scene = TestScene(3, 0.1);
  scene.planar = false;
  const std::string svg = AnimationStill().Svg(scene, 0);
  EXPECT_EQ(Count(svg, "<polygon"), 4);  // three faces of the base, the link's outline
}

TEST(AnimationStillTest, RejectsAFrameOutsideTheRun) {
  EXPECT_THAT([] { AnimationStill().Svg(TestScene(3, 0.1), 3); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("frame 3 of 'test scene', which has 3 frames")));
}

}  // namespace
}  // namespace iac
