#include "diagrams/animation/markup_text.h"

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(MarkupTextTest, EscapesTheFiveSpecialCharacters) {
  EXPECT_EQ(MarkupText("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(MarkupText("plain 1.5 m"), "plain 1.5 m");
}

}  // namespace
}  // namespace iac
