// GuiText through the API under test: a golden of several sizes, the pass appears only with
// text, and a missing font fails naming it.
#include <gtest/gtest.h>

#include "GlTestSupport.h"
#include "scene/Camera.h"
#include "scene/GuiText.h"
#include "builders/BuiltinScenes.h"

namespace td {
namespace {

// Text is all edges: 4/255 as elsewhere, but up to 1% of pixels may differ (glyph edge
// coverage is the most rasteriser-sensitive thing on screen; a wrong glyph changes more).
const ImageTolerance kTextTolerance{4, 0.01};

void addText(Scene& s, const std::string& text, glm::vec2 at, float size, glm::vec3 rgb) {
  GuiText* t = s.createObject("text").addComponent<GuiText>();
  t->text = text;
  t->position = at;
  t->size = size;
  t->color = glm::vec4(rgb, 1.0f);
}

TEST(GuiText, SizesAndColoursMatchTheGolden) {
  const test::Capture c = test::renderHeadless(
      [](Scene& s) {
        s.background = srgb(0.1f, 0.12f, 0.16f);
        s.createObject("camera").addComponent<Camera>();
        addText(s, "Teardrop 0123", {6, 4}, 12, {1, 1, 1});
        addText(s, "AVATAR kerning", {6, 20}, 24, srgb(1.0f, 0.8f, 0.3f));
        addText(s, "Rungholt\nÁÉÍ ñ €", {6, 50}, 40, srgb(0.4f, 0.8f, 1.0f));
      },
      240, 140);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  // No meshes: the frame is a clear, then the text.
  EXPECT_EQ(c.stats.lastFrame.passes, (std::vector<std::string>{"clear", "gui"}));
  EXPECT_EQ(c.stats.lastFrame.drawCalls, 1);  // one font, one draw
  EXPECT_TRUE(test::matchesGolden(c.image, "guitext", kTextTolerance));
}

TEST(GuiText, NoTextNoGuiPass) {
  const test::Capture c = test::renderHeadless(
      [](Scene& s) { s.createObject("camera").addComponent<Camera>(); }, 16, 16);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  EXPECT_EQ(c.stats.lastFrame.passes, std::vector<std::string>{"clear"});
}

TEST(GuiText, FrameTimeOverlayShowsTheFixedStep) {
  const test::Capture c = test::renderHeadless(
      [](Scene& s) {
        s.createObject("camera").addComponent<Camera>();
        addFrameTimeOverlay(s);
      },
      200, 40, 3);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  EXPECT_EQ(c.stats.lastFrame.passes, (std::vector<std::string>{"clear", "gui"}));
  int bright = 0;  // some text pixels were drawn in the top-left corner
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 120; ++x) bright += c.image.at(x, y)[0] > 128 ? 1 : 0;
  EXPECT_GT(bright, 30);
}

TEST(GuiText, MissingFontIsAnErrorNamingIt) {
  const test::Capture c = test::renderHeadless(
      [](Scene& s) {
        s.createObject("camera").addComponent<Camera>();
        GuiText* t = s.createObject("text").addComponent<GuiText>();
        t->text = "x";
        t->font = "/nonexistent/fonts/Missing.ttf";
      },
      16, 16);
  EXPECT_EQ(c.exitCode, 1);
  EXPECT_NE(c.error.find("/nonexistent/fonts/Missing.ttf"), std::string::npos) << c.error;
}

}  // namespace
}  // namespace td
