#include "skein/error.h"
#include "skein/json/json_depth.h"
#include "skein/json/json_reader.h"

#include <gtest/gtest.h>

#include <string>

namespace skein::json {
namespace {

TEST(JsonDepth, CountsArraysAndObjectsButNotStrings) {
  EXPECT_EQ(jsonNestingDepth(""), 0U);
  EXPECT_EQ(jsonNestingDepth("1"), 0U);
  EXPECT_EQ(jsonNestingDepth(R"({"a": [1, {"b": []}]})"), 4U);
  EXPECT_EQ(jsonNestingDepth(R"(["[[[[{{{{"])"), 1U);
  // An escaped quote does not end the string; an escaped backslash does not escape the quote.
  EXPECT_EQ(jsonNestingDepth(R"(["\"[[[[", "\\", [[]]])"), 3U);
}

TEST(JsonDepth, TheLimitIsInclusive) {
  const std::size_t limit = kMaxJsonDepth;
  EXPECT_NO_THROW(requireJsonDepth(std::string(limit, '[') + std::string(limit, ']'), "x.json"));
  try {
    requireJsonDepth("\n  " + std::string(limit + 1, '['), "x.json");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("x.json: JSON nesting is deeper than the limit of 256 levels"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("line 2, column 259"), std::string::npos) << what;
  }
}

TEST(JsonDepth, SixtyThousandBracketsAreRejectedInLinearTime) {
  const std::string text = std::string(60000, '[') + std::string(60000, ']');
  EXPECT_EQ(jsonNestingDepth(text), 60000U);
  EXPECT_THROW(requireJsonDepth(text, "deep.json"), InputError);
}

TEST(DescribeJson, ShowsContainersOneLevelDeepAndShort) {
  // 1000 levels: a recursive dump() would walk them all; the description stops at one level.
  nlohmann::json deep = nlohmann::json::array();
  for (int i = 0; i < 1000; ++i) {
    deep = nlohmann::json::array({std::move(deep)});
  }
  EXPECT_EQ(describeJson(deep), "an array of 1 [[...]]");
  EXPECT_EQ(describeJson(nlohmann::json::parse(R"({"a": {"b": 1}, "c": 2})")),
            R"(an object {"a": {...}, "c": 2})");
  const std::string described = describeJson(nlohmann::json(std::string(1 << 20, 'x')));
  EXPECT_LE(described.size(), 60U) << described;
  EXPECT_EQ(describeJson(nlohmann::json::parse("[1, 2]")), "an array of 2 [1, 2]");
  EXPECT_EQ(describeJson(nlohmann::json("abc")), R"(a string "abc")");
}

}  // namespace
}  // namespace skein::json
