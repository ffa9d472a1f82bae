#include <gtest/gtest.h>

#include "Engine.h"
#include "RenderOptionTable.h"

// The one table of render settings that the CLI, the web core and create() share.
namespace td {
namespace {

TEST(RenderOptionTable, EveryRowRefusesAnEmptyOrNonsenseValue) {
  for (const RenderOption& r : renderOptionTable()) {
    SCOPED_TRACE(r.name);
    EngineOptions o;
    std::string error;
    EXPECT_FALSE(applyRenderOption(r.name, "", o, error));
    EXPECT_EQ(error, std::string("--") + r.name + " : expected " + r.expected);
    EXPECT_FALSE(applyRenderOption(r.name, "nonsense", o, error));
    EXPECT_FALSE(applyRenderOption(r.name, "nan", o, error));
    EXPECT_FALSE(applyRenderOption(r.name, "inf", o, error));
  }
}

TEST(RenderOptionTable, ValuesReachTheEngineOptions) {
  EngineOptions o;
  std::string error;
  EXPECT_TRUE(applyRenderOption("path", "ssao", o, error)) << error;
  EXPECT_EQ(o.renderPath, RenderPath::DeferredSsao);
  // The path's older name still reads, and names itself in errors as written.
  EXPECT_TRUE(applyRenderOption("renderer", "deferred", o, error)) << error;
  EXPECT_EQ(o.renderPath, RenderPath::Deferred);
  EXPECT_FALSE(applyRenderOption("renderer", "raytraced", o, error));
  EXPECT_EQ(error, "--renderer raytraced: expected forward, deferred or ssao");
  EXPECT_TRUE(applyRenderOption("aa", "off", o, error)) << error;
  EXPECT_EQ(o.output.aa, EffectMode::Off);
  EXPECT_TRUE(applyRenderOption("exposure", "2.5", o, error)) << error;
  EXPECT_FLOAT_EQ(o.output.exposure, 2.5f);
  EXPECT_TRUE(applyRenderOption("tone-map", "neutral", o, error)) << error;
  EXPECT_EQ(o.output.toneMap, ToneMap::Neutral);
  EXPECT_TRUE(applyRenderOption("hdr", "on", o, error)) << error;
  EXPECT_EQ(o.output.hdr, EffectMode::On);
  EXPECT_TRUE(applyRenderOption("fxaa-subpixel", "0", o, error)) << error;
  EXPECT_FLOAT_EQ(o.output.fxaaSubpixel, 0.0f);
  EXPECT_TRUE(applyRenderOption("ao-skip-steps", "3.5", o, error)) << error;
  EXPECT_FLOAT_EQ(o.ssao.skipSteps, 3.5f);
  EXPECT_TRUE(applyRenderOption("ao-blur", "0", o, error)) << error;
  EXPECT_FALSE(o.ssao.blur);
  EXPECT_TRUE(applyRenderOption("shadow-cascades", "2", o, error)) << error;
  EXPECT_EQ(o.shadows.cascades, 2);
}

TEST(RenderOptionTable, OutOfRangeValuesNameTheRange) {
  EngineOptions o;
  std::string error;
  EXPECT_FALSE(applyRenderOption("shadow-cascades", "5", o, error));
  EXPECT_EQ(error, "--shadow-cascades 5: expected 1 to " + std::to_string(kMaxShadowCascades));
  EXPECT_EQ(o.shadows.cascades, ShadowSettings{}.cascades);  // a refused value changes nothing
  EXPECT_FALSE(applyRenderOption("exposure", "-1", o, error));
  EXPECT_FALSE(applyRenderOption("fxaa-threshold", "1.5", o, error));
  EXPECT_EQ(error, "--fxaa-threshold 1.5: expected a number from 0 to 1");
}

TEST(RenderOptionTable, AnUnknownNameIsNotARenderSetting) {
  EngineOptions o;
  std::string error = "stale";
  EXPECT_FALSE(applyRenderOption("shadowz", "on", o, error));
  EXPECT_TRUE(error.empty());
  EXPECT_EQ(findRenderOption("shadowz"), nullptr);
  EXPECT_NE(findRenderOption("aa"), nullptr);
}

}  // namespace
}  // namespace td
