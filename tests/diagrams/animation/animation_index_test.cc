#include "diagrams/animation/animation_index.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace iac {
namespace {

using ::testing::HasSubstr;

TEST(AnimationIndexTest, LinksEveryRunWithItsStillAndTitle) {
  const std::string html = AnimationIndex::Html(
      "Runs & results", {{"fig2 <adaptive>", "fig2.html", "fig2.svg"},
                         {"spatial", "runs/spatial.html", "runs/spatial.svg"}});
  EXPECT_THAT(html, HasSubstr("<title>Runs &amp; results</title>"));
  EXPECT_THAT(html,
              HasSubstr("<a href=\"fig2.html\"><img src=\"fig2.svg\" alt=\"fig2 &lt;adaptive&gt;\">"
                        "<span>fig2 &lt;adaptive&gt;</span></a>"));
  EXPECT_THAT(html, HasSubstr("<a href=\"runs/spatial.html\"><img src=\"runs/spatial.svg\""));
  EXPECT_LT(html.find("fig2.html"), html.find("spatial.html"));
  EXPECT_EQ(html.find("http"), std::string::npos);
}

}  // namespace
}  // namespace iac
