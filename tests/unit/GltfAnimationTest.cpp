// glTF animations: the loader reads them exactly (times, values, interpolation, channels),
// refuses broken ones naming the file and the JSON pointer, skips morph target weights with a
// warning; the builder puts a player on the model's root that moves the nodes. Every file is
// written here, at test time (GltfTestFiles.h). Keys and times are short binary fractions, so
// read-back and the poses are exact.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <glm/gtc/quaternion.hpp>

#include "ErrorAssertions.h"
#include "GltfTestFiles.h"
#include "assets/GltfLoader.h"
#include "builders/GltfScene.h"
#include "builders/ModelTextures.h"
#include "core/InputLimits.h"
#include "scene/NodeAnimation.h"

namespace td {
namespace {

using namespace test;

const float kHalf = std::sqrt(0.5f);

// A sampler over two new accessors: the times (SCALAR float) and the values (floats of `type`).
json sampler(Builder& b, const std::vector<float>& times, const std::vector<float>& values, const char* type,
             size_t perElement, const char* interpolation) {
  return {{"input", b.floats(times, "SCALAR", 1)},
          {"output", b.floats(values, type, perElement)},
          {"interpolation", interpolation}};
}

json channel(int samplerIndex, int node, const char* path) {
  return {{"sampler", samplerIndex}, {"target", {{"node", node}, {"path", path}}}};
}

// Two nodes, "mover" with the child "spinner", and the animation "dance":
//   mover translation LINEAR at 0, 0.5, 1 s: (0,0,0), (1,2,3), (-4,0.25,8);
//   spinner rotation STEP at 0, 1 s: identity, 90 degrees about +Y;
//   mover scale CUBICSPLINE at 0, 2 s: (1,1,1) with out-tangent (0.5,0,0), then (2,3,4) with
//   in-tangent (-0.5,0,0) (the first in- and last out-tangent 0).
Builder dance() {
  Builder b;
  b.doc["nodes"] = json::array({{{"name", "mover"}, {"children", {1}}}, {{"name", "spinner"}}});
  b.doc["scenes"] = json::array({{{"nodes", {0}}}});
  json samplers = json::array();
  samplers.push_back(sampler(b, {0, 0.5f, 1}, {0, 0, 0, 1, 2, 3, -4, 0.25f, 8}, "VEC3", 3, "LINEAR"));
  samplers.push_back(sampler(b, {0, 1}, {0, 0, 0, 1, 0, kHalf, 0, kHalf}, "VEC4", 4, "STEP"));
  samplers.push_back(sampler(b, {0, 2}, {0, 0, 0, 1, 1, 1, 0.5f, 0, 0, -0.5f, 0, 0, 2, 3, 4, 0, 0, 0}, "VEC3", 3,
                             "CUBICSPLINE"));
  b.doc["animations"] = json::array({{{"name", "dance"},
                                      {"samplers", samplers},
                                      {"channels", json::array({channel(0, 0, "translation"),
                                                                channel(1, 1, "rotation"),
                                                                channel(2, 0, "scale")})}}});
  return b;
}

TEST(GltfAnimation, TranslationRotationAndScaleAreReadExactly) {
  const std::string path = dance().gltf(tempDir("anim-read"));
  const GltfModel m = load(path);
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
  ASSERT_EQ(m.animations.size(), 1u);
  const GltfAnimation& a = m.animations[0];
  EXPECT_EQ(a.name, "dance");
  ASSERT_EQ(a.samplers.size(), 3u);
  ASSERT_EQ(a.channels.size(), 3u);
  const struct {
    int sampler, node;
    GltfAnimationPath path;
  } channels[] = {{0, 0, GltfAnimationPath::Translation}, {1, 1, GltfAnimationPath::Rotation},
                  {2, 0, GltfAnimationPath::Scale}};
  for (size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(a.channels[c].sampler, channels[c].sampler) << c;
    EXPECT_EQ(a.channels[c].node, channels[c].node) << c;
    EXPECT_EQ(a.channels[c].path, channels[c].path) << c;
  }
  const GltfAnimationSampler& t = a.samplers[0];
  EXPECT_TRUE(t.read);
  EXPECT_EQ(t.interpolation, GltfInterpolation::Linear);
  EXPECT_EQ(t.times, (std::vector<float>{0, 0.5f, 1}));
  EXPECT_EQ(t.values, (std::vector<glm::vec4>{{0, 0, 0, 0}, {1, 2, 3, 0}, {-4, 0.25f, 8, 0}}));
  const GltfAnimationSampler& r = a.samplers[1];
  EXPECT_EQ(r.interpolation, GltfInterpolation::Step);
  EXPECT_EQ(r.times, (std::vector<float>{0, 1}));
  EXPECT_EQ(r.values, (std::vector<glm::vec4>{{0, 0, 0, 1}, {0, kHalf, 0, kHalf}}));
  const GltfAnimationSampler& s = a.samplers[2];
  EXPECT_EQ(s.interpolation, GltfInterpolation::CubicSpline);
  EXPECT_EQ(s.times, (std::vector<float>{0, 2}));
  EXPECT_EQ(s.values, (std::vector<glm::vec4>{
                          {0, 0, 0, 0}, {1, 1, 1, 0}, {0.5f, 0, 0, 0}, {-0.5f, 0, 0, 0}, {2, 3, 4, 0}, {0, 0, 0, 0}}));
  EXPECT_EQ(a.duration(), 2.0f);
  // The same through a data: URI and a GLB.
  for (const std::string& other : {dance().embedded(tempDir("anim-embedded")), dance().binary(tempDir("anim-glb"))}) {
    const GltfModel o = load(other);
    ASSERT_EQ(o.animations.size(), 1u) << other;
    EXPECT_EQ(o.animations[0].samplers[2].values, s.values) << other;
  }
}

// glTF 2.0, 3.11: rotation keys may be normalized bytes or shorts, decoded by the accessor
// formulas (i16: max(c / 32767, -1)).
TEST(GltfAnimation, NormalizedIntegerRotationsAreDecoded) {
  Builder b = dance();
  const int times = b.floats({0, 1}, "SCALAR", 1);
  const int keys = b.accessor(b.view(std::vector<int16_t>{0, 0, 0, 32767, 0, 23170, 0, 23170}), 5122, 2, "VEC4", true);
  b.doc["animations"][0]["samplers"][1] = {{"input", times}, {"output", keys}, {"interpolation", "LINEAR"}};
  const GltfModel m = load(b.gltf(tempDir("anim-short")));
  ASSERT_EQ(m.animations.size(), 1u);
  const float c = 23170.0f / 32767.0f;
  EXPECT_EQ(m.animations[0].samplers[1].values, (std::vector<glm::vec4>{{0, 0, 0, 1}, {0, c, 0, c}}));
}

TEST(GltfAnimation, WeightsChannelsAreSkippedWithAWarningNamingTheAnimation) {
  Builder b = dance();
  b.doc["animations"][0]["samplers"].push_back(sampler(b, {0, 1}, {0, 1}, "SCALAR", 1, "LINEAR"));
  b.doc["animations"][0]["channels"].push_back(channel(3, 0, "weights"));
  const std::string path = b.gltf(tempDir("anim-weights"));
  const GltfModel m = load(path);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.warnings[0], path + ": /animations/0 ('dance'): 1 weights channel(s) skipped (morph targets are "
                                  "not read)");
  ASSERT_EQ(m.animations.size(), 1u);
  EXPECT_EQ(m.animations[0].channels.size(), 3u);
  EXPECT_FALSE(m.animations[0].samplers[3].read);  // its SCALAR output is never read
}

TEST(GltfAnimationBadFiles, InputTimesNotIncreasing) {
  Builder b = dance();
  b.doc["animations"][0]["samplers"][0]["input"] = b.floats({0, 1, 1}, "SCALAR", 1);
  const std::string path = b.gltf(tempDir("anim-increasing"));
  EXPECT_EQ(failure(path), path + ": /animations/0/samplers/0: input times are not increasing: time 2 (1) is not "
                                  "after time 1 (1); glTF requires time[n + 1] > time[n]");
}

TEST(GltfAnimationBadFiles, OutputCountThatDoesNotMatchTheKeyframes) {
  Builder b = dance();
  b.doc["animations"][0]["samplers"][0]["output"] =
      b.floats({0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4, 4}, "VEC3", 3);
  std::string path = b.gltf(tempDir("anim-count"));
  EXPECT_EQ(failure(path), path + ": /animations/0/samplers/0: output count 5 does not match 3 keyframes (LINEAR "
                                  "takes one per keyframe)");
  // CUBICSPLINE takes three per key, and two keys at least.
  Builder c = dance();
  c.doc["animations"][0]["samplers"][2]["output"] = c.floats({0, 0, 0, 1, 1, 1}, "VEC3", 3);
  path = c.gltf(tempDir("anim-cubic-count"));
  EXPECT_EQ(failure(path), path + ": /animations/0/samplers/2: output count 2 does not match 2 keyframes "
                                  "(CUBICSPLINE takes 3 per keyframe: in-tangent, value, out-tangent)");
  Builder d = dance();
  d.doc["animations"][0]["samplers"][2] = sampler(d, {0}, {0, 0, 0, 1, 1, 1, 0, 0, 0}, "VEC3", 3, "CUBICSPLINE");
  path = d.gltf(tempDir("anim-cubic-one"));
  EXPECT_EQ(failure(path), path + ": /animations/0/samplers/2: CUBICSPLINE with 1 keyframe (glTF requires at "
                                  "least 2)");
}

TEST(GltfAnimationBadFiles, NonFiniteOrNegativeTimesAndNonFiniteValues) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  Builder b = dance();
  b.doc["animations"][0]["samplers"][0]["input"] = b.floats({0, nan, 1}, "SCALAR", 1);
  std::string path = b.gltf(tempDir("anim-nan-time"));
  EXPECT_EQ(failure(path), path + ": /animations/0/samplers/0: input time 1 is not finite (nan)");
  Builder c = dance();
  c.doc["animations"][0]["samplers"][0]["input"] = c.floats({-1, 0, 1}, "SCALAR", 1);
  path = c.gltf(tempDir("anim-negative-time"));
  EXPECT_EQ(failure(path), path + ": /animations/0/samplers/0: input time 0 is -1 (glTF requires time[0] >= 0)");
  Builder d = dance();
  const int output = d.floats({0, 0, 0, 1, inf, 3, 0, 0, 0}, "VEC3", 3);
  d.doc["animations"][0]["samplers"][0]["output"] = output;
  path = d.gltf(tempDir("anim-inf-value"));
  EXPECT_EQ(failure(path), path + ": /animations/0/samplers/0/output: /accessors/" + std::to_string(output) +
                               ": element 1 is not finite (inf)");
}

TEST(GltfAnimationBadFiles, ChannelToAMissingNodeOrAnUnknownPath) {
  Builder b = dance();
  b.doc["animations"][0]["channels"][0]["target"]["node"] = 9;
  std::string path = b.gltf(tempDir("anim-node"));
  EXPECT_EQ(failure(path), path + ": /animations/0/channels/0/target/node: node 9 does not exist (the file has 2)");
  Builder c = dance();
  c.doc["animations"][0]["channels"][1]["target"]["path"] = "color";
  path = c.gltf(tempDir("anim-path"));
  EXPECT_EQ(failure(path), path + ": /animations/0/channels/1/target/path: 'color' is not translation, rotation, "
                                  "scale or weights");
  Builder d = dance();
  d.doc["animations"][0]["channels"][2]["sampler"] = 7;
  path = d.gltf(tempDir("anim-sampler"));
  EXPECT_EQ(failure(path), path + ": /animations/0/channels/2/sampler: sampler 7 does not exist (the animation "
                                  "has 3)");
  Builder e = dance();
  e.doc["animations"][0]["channels"].push_back(channel(0, 0, "translation"));
  path = e.gltf(tempDir("anim-twice"));
  EXPECT_EQ(failure(path), path + ": /animations/0/channels/3/target: node 0 translation is animated twice in one "
                                  "animation (glTF forbids it)");
}

TEST(GltfAnimationBadFiles, WrongTypesAndMissingFieldsNameTheirPointer) {
  Builder b = dance();
  b.doc["animations"][0]["samplers"][0].erase("output");
  std::string path = b.gltf(tempDir("anim-no-output"));
  EXPECT_EQ(failure(path), path + ": /animations/0/samplers/0: no output (glTF requires it)");
  Builder c = dance();
  c.doc["animations"][0]["samplers"][1]["interpolation"] = "BEZIER";
  path = c.gltf(tempDir("anim-interpolation"));
  EXPECT_EQ(failure(path), path + ": /animations/0/samplers/1/interpolation: 'BEZIER' is not LINEAR, STEP or "
                                  "CUBICSPLINE");
  // Times are floats; translations are floats (only rotations may be normalized integers).
  Builder d = dance();
  const int times = d.accessor(d.view(std::vector<uint8_t>{0, 1, 2}), 5121, 3, "SCALAR");
  d.doc["animations"][0]["samplers"][0]["input"] = times;
  path = d.gltf(tempDir("anim-byte-times"));
  EXPECT_EQ(failure(path), path + ": /animations/0/samplers/0/input: /accessors/" + std::to_string(times) +
                               ": componentType 5121 where FLOAT (5126) is expected (keyframe times are floats)");
  Builder e = dance();
  const int keys = e.accessor(e.view(std::vector<int16_t>{0, 0, 0, 1, 1, 1, 2, 2, 2}), 5122, 3, "VEC3", true);
  e.doc["animations"][0]["samplers"][0]["output"] = keys;
  path = e.gltf(tempDir("anim-short-translation"));
  EXPECT_EQ(failure(path), path + ": /animations/0/samplers/0/output: /accessors/" + std::to_string(keys) +
                               ": componentType 5122 normalized where FLOAT is expected for translation");
  Builder f = dance();
  f.doc["animations"][0]["channels"][0]["target"]["node"] = "mover";
  path = f.gltf(tempDir("anim-node-type"));
  EXPECT_EQ(failure(path), path + ": /animations/0/channels/0/target/node: \"mover\" where an integer from 0 to "
                                  "2147483647 is expected");
}

// Channels sharing a sampler each cost a copy of it in the player, so the keyframes of all
// channels together are bounded (file.gltf-bytes as floats) before they are read: 1000 keys
// (1000 times + 1000 values of 4 floats) per channel against 16384 floats fail at the fourth.
TEST(GltfAnimationBadFiles, KeyframesOverTheSizeLimitAreRefusedBeforeReading) {
  Builder b;
  std::vector<float> times(1000);
  for (size_t i = 0; i < times.size(); ++i) times[i] = float(i);
  const int input = b.floats(times, "SCALAR", 1);
  const int output = b.accessor(-1, kFloat, 1000, "VEC3");  // zeros: no bufferView
  json channels = json::array();
  for (int n = 0; n < 4; ++n) {
    b.doc["nodes"].push_back({{"name", "n" + std::to_string(n)}});
    channels.push_back(channel(0, n, "translation"));
  }
  b.doc["animations"] = json::array(
      {{{"samplers", json::array({{{"input", input}, {"output", output}}})}, {"channels", channels}}});
  const std::string path = b.gltf(tempDir("anim-limit"));
  InputLimits limits;
  limits.gltfFileBytes = 65536;  // the .bin is 4000 bytes, the .gltf a few hundred
  ScopedInputLimits scoped(limits);
  const std::string error = failure(path, ErrorId::InputLimit);
  EXPECT_EQ(error.rfind(path + ": /animations/0/channels/3: the animations' keyframes come to more than 16384 "
                               "floats in all",
                        0),
            0u)
      << error;
  EXPECT_NE(error.find("file.gltf-bytes"), std::string::npos) << error;
}

// The builder's player: the pose after 0.5 s and 0.75 s of frames is the clip's, on the nodes'
// objects. Scale at 0.5 s is the Hermite spline at u = 1/4 over td = 2 (h00 0.84375, h10
// 0.140625, h01 0.15625, h11 -0.046875): x = 0.84375 + 2*0.140625*0.5 + 0.15625*2 +
// 2*(-0.046875)*(-0.5) = 1.34375, y = 0.84375 + 0.15625*3 = 1.3125, z = 0.84375 + 0.15625*4 =
// 1.46875.
TEST(GltfAnimation, TheBuilderPutsAPlayerOnTheRootThatMovesTheNodes) {
  const GltfModel model = load(dance().gltf(tempDir("anim-scene")));
  Scene scene;
  ModelTextures textures;
  GltfSceneReport report;
  GameObject& root = addGltfModel(model, "model", scene, textures, &report);
  EXPECT_EQ(report.animations, 1u);
  const std::vector<NodeAnimation*> players = root.getComponents<NodeAnimation>();
  ASSERT_EQ(players.size(), 1u);
  EXPECT_TRUE(players[0]->playing() && players[0]->looping());
  EXPECT_EQ(players[0]->duration(), 2.0);
  EXPECT_EQ(players[0]->clip().name, "dance");
  GameObject* mover = scene.find("mover");
  GameObject* spinner = scene.find("spinner");
  ASSERT_TRUE(mover && spinner);
  for (int i = 0; i < 4; ++i) scene.updateScripts(0.125);
  EXPECT_EQ(mover->transform().position(), glm::vec3(1, 2, 3));
  EXPECT_EQ(mover->transform().scale(), glm::vec3(1.34375f, 1.3125f, 1.46875f));
  EXPECT_EQ(spinner->transform().rotation(), glm::quat(1, 0, 0, 0));  // STEP: the first key until 1 s
  scene.updateScripts(0.25);
  EXPECT_EQ(mover->transform().position(), glm::vec3(-1.5f, 1.125f, 5.5f));  // the mean of the keys at 0.5 and 1
  scene.updateScripts(0.25);
  const glm::quat r = spinner->transform().rotation();
  EXPECT_NEAR(r.y, kHalf, 1e-6f);  // 1e-6: setRotation normalizes the float key
  EXPECT_NEAR(r.w, kHalf, 1e-6f);
  EXPECT_NE(report.toJson().find("\"animations\":1"), std::string::npos) << report.toJson();
}

// A second animation gets its own player, paused; a channel on a node outside the scene shown
// is left out with a warning.
TEST(GltfAnimation, LaterAnimationsArePausedAndChannelsOutsideTheSceneAreLeftOut) {
  Builder b = dance();
  b.doc["nodes"].push_back({{"name", "elsewhere"}});  // a root the default scene does not list
  json second = {{"name", "hop"},
                 {"samplers", json::array({sampler(b, {0, 1}, {0, 0, 0, 0, 5, 0}, "VEC3", 3, "LINEAR")})},
                 {"channels", json::array({channel(0, 0, "translation"), channel(0, 2, "translation")})}};
  b.doc["animations"].push_back(second);
  const GltfModel model = load(b.gltf(tempDir("anim-two")));
  Scene scene;
  ModelTextures textures;
  GltfSceneReport report;
  GameObject& root = addGltfModel(model, "model", scene, textures, &report);
  EXPECT_EQ(report.animations, 2u);
  const std::vector<NodeAnimation*> players = root.getComponents<NodeAnimation>();
  ASSERT_EQ(players.size(), 2u);
  EXPECT_TRUE(players[0]->playing());
  EXPECT_FALSE(players[1]->playing());
  EXPECT_EQ(players[1]->trackCount(), 1u);
  ASSERT_FALSE(report.warnings.empty());
  EXPECT_EQ(report.warnings.back(), "/animations/1/channels/1: node 2 is not in the scene shown; the channel is not "
                                    "played");
}

}  // namespace
}  // namespace td
