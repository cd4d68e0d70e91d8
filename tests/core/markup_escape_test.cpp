#include "core/markup_escape.h"

#include <gtest/gtest.h>

namespace rescueplan {
namespace {

TEST(EscapeMarkup, WritesTheFiveSpecialCharactersAsReferences) {
  EXPECT_EQ(escape_markup(R"(a<b>&"c'd)"), "a&lt;b&gt;&amp;&quot;c&#39;d");
  EXPECT_EQ(escape_markup("plain text"), "plain text");
  EXPECT_EQ(escape_markup("&amp;"), "&amp;amp;");  // already escaped text is escaped again, as it must be
}

}  // namespace
}  // namespace rescueplan
