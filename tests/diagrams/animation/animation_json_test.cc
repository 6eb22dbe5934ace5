#include "diagrams/animation/animation_json.h"

#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/diagrams/animation/animation_test_scene.h"
#include "tests/diagrams/json_reader.h"

namespace iac {
namespace {

TEST(AnimationJsonTest, KeepsFramesAtMostAtTheFrameRate) {
  const AnimationScene scene = TestScene(10001, 1e-3);  // 10 s logged every 1 ms
  const std::vector<size_t> kept = AnimationJson::KeptFrames(scene, 50);
  ASSERT_EQ(kept.size(), 501u);  // every 20th
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept[1], 20u);
  EXPECT_EQ(kept.back(), 10000u);
  EXPECT_EQ(AnimationJson::KeptFrames(scene, 0).size(), 10001u);
  const std::vector<size_t> at60 = AnimationJson::KeptFrames(scene, 60);
  for (size_t j = 1; j + 1 < at60.size(); ++j)
    EXPECT_GE(scene.frames[at60[j]].t - scene.frames[at60[j - 1]].t, 1.0 / 60 - 1e-9);
}

TEST(AnimationJsonTest, KeepsBothFramesAroundAVisibilityChange) {
  AnimationScene scene = TestScene(1001, 1e-3);
  for (size_t k = 0; k < 503; ++k) scene.frames[k].visible[1] = false;  // shown from frame 503
  const std::vector<size_t> kept = AnimationJson::KeptFrames(scene, 10);
  EXPECT_THAT(kept, ::testing::IsSupersetOf({size_t{500}, size_t{502}, size_t{503}, size_t{603}}));
  EXPECT_EQ(kept.size(), 13u);  // 0, 100, ..., 500, 502, 503, 603, ..., 903, 1000
}

TEST(AnimationJsonTest, ParsesBackWithTheSceneInIt) {
  const AnimationScene scene = TestScene(101, 0.01);
  const JsonValue json = JsonReader::Parse(AnimationJson::Write(scene, 20));
  EXPECT_EQ(json["title"].text, "test scene");
  EXPECT_TRUE(json["planar"].boolean);
  EXPECT_EQ(json["frames_in_run"].number, 101);
  ASSERT_EQ(json["bodies"].items.size(), 2u);
  const JsonValue& link = json["bodies"][1];
  EXPECT_EQ(link["name"].text, "link");
  EXPECT_EQ(link["shapes"][0]["kind"].text, "capsule");
  EXPECT_EQ(link["shapes"][0]["size"][1].number, 2);
  EXPECT_EQ(link["shapes"][0]["q"][0].number, 0.7071);  // z onto x: 90 deg about y
  EXPECT_EQ(link["shapes"][0]["colour"].text, "#e76f51");
  const size_t frames = json["t"].items.size();
  EXPECT_EQ(frames, 21u);  // 1 s at 20 Hz
  for (const char* key : {"poses", "visible", "ee", "desired", "error"})
    EXPECT_EQ(json[key].items.size(), frames) << key;
  EXPECT_EQ(json["t"][20].number, 1.0);
  EXPECT_EQ(json["poses"][0].items.size(), 14u);
  EXPECT_EQ(json["poses"][20][3].number, 0.9988);  // cos(0.05): the base's w, to 1e-4
  EXPECT_EQ(json["visible"][0].text, "11");
  EXPECT_EQ(json["ee"][20][1].number, 0.1);
  EXPECT_EQ(json["error"][3].number, 0.001);
  EXPECT_EQ(json["obstacles"][0]["r"].number, 0.2);
  EXPECT_EQ(json["markers"][0]["name"].text, "release");
  EXPECT_EQ(json["markers"][0]["t"].number, 0.5);
}

TEST(AnimationJsonTest, WritesRoundedNumbers) {
  AnimationScene scene = TestScene(2, 1.0);
  scene.frames[1].end_effector = {1.23456789, -0.00004, 1e-9};
  scene.frames[1].tracking_error = 1.234567e-5;
  const std::string json = AnimationJson::Write(scene, 0);
  EXPECT_THAT(json, ::testing::HasSubstr("[1.2346,0,0]"));  // no "-0"
  EXPECT_THAT(json, ::testing::HasSubstr("\"error\":[0.001,1.235e-05]"));
}

TEST(AnimationJsonTest, QuotesStringsSafelyForAScriptElement) {
  EXPECT_EQ(AnimationJson::Quote("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(AnimationJson::Quote("</script>&\n"), "\"\\u003c/script\\u003e\\u0026\\u000a\"");
  AnimationScene scene = TestScene(2, 0.1);
  scene.title = "</script><b>";
  EXPECT_EQ(JsonReader::Parse(AnimationJson::Write(scene, 0))["title"].text, scene.title);
}

TEST(AnimationJsonTest, ValidatesTheSceneFirst) {
  AnimationScene scene = TestScene(2, 0.1);
  scene.frames[1].poses.clear();
  EXPECT_THROW(AnimationJson::Write(scene, 0), std::invalid_argument);
}

}  // namespace
}  // namespace iac
