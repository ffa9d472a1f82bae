// Error ids: stable, listed in docs/errors.md, and read back from messages.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "core/ErrorId.h"

namespace td {
namespace {

TEST(ErrorIds, NamesAreUniqueAndReadBack) {
  std::set<std::string_view> names;
  for (const ErrorIdInfo& info : allErrorIds()) {
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    const std::string m = withErrorId(info.id, "x.png: something went wrong");
    EXPECT_EQ(errorIdOf(m), info.id) << m;
    EXPECT_EQ(m.rfind("x.png: something went wrong", 0), 0u) << "the message comes first: " << m;
  }
}

TEST(ErrorIds, MessagesWithoutAKnownIdHaveNone) {
  EXPECT_EQ(errorIdOf(""), ErrorId::None);
  EXPECT_EQ(errorIdOf("plain words"), ErrorId::None);
  EXPECT_EQ(errorIdOf("an array [1, 2]"), ErrorId::None);  // brackets that are no id
  EXPECT_EQ(errorIdOf("x [image.no-such-id]"), ErrorId::None);
  EXPECT_EQ(withErrorId(ErrorId::None, "m"), "m");
}

TEST(ErrorIds, TheFirstIdStandsWhenACallerTagsAgain) {
  const std::string inner = withErrorId(ErrorId::ImageTooLarge, "a.png: too big");
  const std::string outer = withErrorId(ErrorId::FileRead, inner);
  EXPECT_EQ(errorIdOf(outer), ErrorId::ImageTooLarge) << outer;
  EXPECT_EQ(outer, inner);
  EXPECT_EQ(errorIdOf(inner + "\n(hot reload: a note)"), ErrorId::ImageTooLarge);  // notes after it
  EXPECT_EQ(errorIdOf("x [json.syntax] then [1, 2]"), ErrorId::JsonSyntax);
}

TEST(ErrorIds, DocsListEveryIdAndNoOther) {
  std::ifstream in(std::string(TEARDROP_TEST_DIR) + "/../docs/errors.md");
  ASSERT_TRUE(in) << "docs/errors.md";
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  std::set<std::string> documented;
  const std::regex row(R"(\n\| `([a-z0-9.-]+)` \|)");
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), row); it != std::sregex_iterator(); ++it)
    documented.insert((*it)[1]);
  std::set<std::string> defined;
  for (const ErrorIdInfo& info : allErrorIds()) defined.insert(std::string(info.name));
  EXPECT_EQ(documented, defined);
}

}  // namespace
}  // namespace td
