#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "render/OutputTransform.h"

// The CPU side of the output transform (what clear colours use and the GPU tests compare to).
namespace td {
namespace {

TEST(OutputTransform, EncodeIsTheSrgbCurveAndClampsBadValues) {
  EXPECT_FLOAT_EQ(encodeSrgb(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(encodeSrgb(1.0f), 1.0f);
  EXPECT_NEAR(encodeSrgb(0.5f), 0.7354f, 1e-4);
  EXPECT_FLOAT_EQ(encodeSrgb(0.002f), 0.002f * 12.92f);
  EXPECT_FLOAT_EQ(encodeSrgb(std::numeric_limits<float>::quiet_NaN()), 0.0f);
  EXPECT_FLOAT_EQ(encodeSrgb(std::numeric_limits<float>::infinity()), 0.0f);
  EXPECT_FLOAT_EQ(encodeSrgb(7.0f), 1.0f);
}

TEST(OutputTransform, NeutralKeepsMidtonesAndRollsOffHighlights) {
  // Below 0.76 (after the 0.04 offset) colours pass unchanged but for the offset.
  const glm::vec3 mid = toneMap(glm::vec3(0.5f, 0.3f, 0.2f), ToneMap::Neutral);
  EXPECT_NEAR(mid.r, 0.46f, 1e-6);
  EXPECT_NEAR(mid.g, 0.26f, 1e-6);
  // Highlights approach 1 and never pass it; order is kept.
  float previous = 0.0f;
  for (float v : {0.8f, 1.0f, 2.0f, 10.0f, 1000.0f}) {
    const float out = toneMap(glm::vec3(v), ToneMap::Neutral).r;
    EXPECT_GT(out, previous);
    EXPECT_LE(out, 1.0f);
    previous = out;
  }
  EXPECT_GT(previous, 0.99f);
}

TEST(OutputTransform, AcesIsNarkowiczsFit) {
  EXPECT_NEAR(toneMap(glm::vec3(1.0f), ToneMap::Aces).r, 2.54f / 3.16f, 1e-6);
  EXPECT_FLOAT_EQ(toneMap(glm::vec3(0.0f), ToneMap::Aces).r, 0.0f);
  EXPECT_EQ(toneMap(glm::vec3(3.0f), ToneMap::None), glm::vec3(3.0f));
}

TEST(OutputTransform, ExposureScalesLightAndBadExposuresAreBounded) {
  OutputSettings s;
  s.exposure = 2.0f;
  EXPECT_NEAR(outputTransform(glm::vec3(0.25f), s).r, encodeSrgb(0.5f), 1e-6);
  EXPECT_FLOAT_EQ(safeExposure(std::numeric_limits<float>::quiet_NaN()), 1.0f);
  EXPECT_FLOAT_EQ(safeExposure(-3.0f), 0.0f);
  EXPECT_FLOAT_EQ(safeExposure(std::numeric_limits<float>::infinity()), kMaxExposure);
  // Non-finite light is black, never NaN.
  const glm::vec3 bad = outputTransform(glm::vec3(std::numeric_limits<float>::quiet_NaN(), INFINITY, -1.0f), s);
  EXPECT_EQ(bad, glm::vec3(0.0f));
  EXPECT_EQ(displayLight(glm::vec3(4.0f), s), glm::vec3(1.0f));
}

}  // namespace
}  // namespace td
