#include "GltfAnimations.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "GltfTinygltf.h"

#include "GltfAccessors.h"
#include "core/ErrorId.h"
#include "core/InputLimits.h"
#include "core/QuotedText.h"

namespace td::gltf {

namespace {

using nlohmann::json;

const char* pathName(GltfAnimationPath p) {
  switch (p) {
    case GltfAnimationPath::Translation: return "translation";
    case GltfAnimationPath::Rotation: return "rotation";
    case GltfAnimationPath::Scale: return "scale";
  }
  return "";
}

const char* interpolationName(GltfInterpolation i) {
  switch (i) {
    case GltfInterpolation::Linear: return "LINEAR";
    case GltfInterpolation::Step: return "STEP";
    case GltfInterpolation::CubicSpline: return "CUBICSPLINE";
  }
  return "";
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

bool isNormalizedByteOrShort(const tinygltf::Accessor& a) {
  return a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
                          a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                          a.componentType == TINYGLTF_COMPONENT_TYPE_SHORT ||
                          a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
}

struct AnimationReader {
  const tinygltf::Model& model;
  const std::string& file;
  GltfModel& out;
  std::string& error;
  // Floats of keyframe data kept for all channels together (a sampler counts once per channel
  // using it: the scene's player copies it per channel), bounded before anything is read.
  uint64_t keptFloats = 0;

  bool fail(const std::string& why, ErrorId id = ErrorId::GltfInvalid) {
    error = withErrorId(id, file + ": " + why);
    return false;
  }

  // Reserves the floats `sampler`'s accessors will keep, before they are read (in 64 bits:
  // size_t is 32 in WebAssembly).
  bool reserve(const std::string& where, int input, int output) {
    const auto count = [&](int index) -> uint64_t {
      return index >= 0 && size_t(index) < model.accessors.size() ? model.accessors[size_t(index)].count : 0;
    };
    const uint64_t limit = uint64_t(inputLimits().gltfFileBytes) / 4;
    if (count(input) > limit || count(output) > limit || (keptFloats += count(input) + 4 * count(output)) > limit)
      return fail(where + ": the animations' keyframes come to more than " + std::to_string(limit) +
                      " floats in all, more than a glTF file may hold, " + overLimit(&InputLimits::gltfFileBytes),
                  ErrorId::InputLimit);
    return true;
  }

  bool times(const std::string& where, int input, std::vector<float>& out) {
    size_t count = 0;
    int components = 0;
    std::string why;
    if (!readFloatAccessor(model, input, {1}, out, count, components, why))
      return fail(where + "/input: " + why);
    const tinygltf::Accessor& a = model.accessors[size_t(input)];
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
      return fail(where + "/input: " + accessorPointer(input) + ": componentType " +
                  std::to_string(a.componentType) + " where FLOAT (5126) is expected (keyframe times are floats)");
    for (size_t k = 0; k < count; ++k) {
      if (!std::isfinite(out[k]))
        return fail(where + ": input time " + std::to_string(k) + " is not finite (" + number(out[k]) + ")");
      if (k == 0 && out[0] < 0.0f)
        return fail(where + ": input time 0 is " + number(out[0]) + " (glTF requires time[0] >= 0)");
      if (k > 0 && !(out[k] > out[k - 1]))
        return fail(where + ": input times are not increasing: time " + std::to_string(k) + " (" +
                    number(out[k]) + ") is not after time " + std::to_string(k - 1) + " (" +
                    number(out[k - 1]) + "); glTF requires time[n + 1] > time[n]");
    }
    return true;
  }

  bool values(const std::string& where, int output, GltfAnimationPath path, GltfInterpolation interpolation,
              size_t keys, std::vector<glm::vec4>& dst) {
    const bool rotation = path == GltfAnimationPath::Rotation;
    std::vector<float> flat;
    size_t count = 0;
    int components = 0;
    std::string why;
    if (!readFloatAccessor(model, output, {rotation ? 4 : 3}, flat, count, components, why))
      return fail(where + "/output: " + why + " (" + pathName(path) + " keyframes)");
    // glTF 2.0, 3.11: translation and scale are float; rotation float or a normalized
    // (signed or unsigned) byte or short.
    const tinygltf::Accessor& a = model.accessors[size_t(output)];
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !(rotation && isNormalizedByteOrShort(a)))
      return fail(where + "/output: " + accessorPointer(output) + ": componentType " +
                  std::to_string(a.componentType) + (a.normalized ? " normalized" : "") + " where FLOAT" +
                  (rotation ? " or a normalized byte or short" : "") + " is expected for " + pathName(path));
    const bool cubic = interpolation == GltfInterpolation::CubicSpline;
    const size_t expected = cubic ? 3 * keys : keys;
    if (count != expected)
      return fail(where + ": output count " + std::to_string(count) + " does not match " + std::to_string(keys) +
                  " keyframes (" + interpolationName(interpolation) + " takes " +
                  (cubic ? "3 per keyframe: in-tangent, value, out-tangent)" : "one per keyframe)"));
    dst.assign(count, glm::vec4(0.0f));
    for (size_t i = 0; i < count; ++i) {
      for (int c = 0; c < components; ++c) {
        const float v = flat[i * size_t(components) + size_t(c)];
        if (!std::isfinite(v))
          return fail(where + "/output: " + accessorPointer(output) + ": element " + std::to_string(i) +
                      " is not finite (" + number(v) + ")");
        dst[i][c] = v;
      }
      // A rotation key (not a tangent) must have a direction to normalize to.
      if (rotation && (!cubic || i % 3 == 1) && dst[i] == glm::vec4(0.0f))
        return fail(where + "/output: " + accessorPointer(output) + ": element " + std::to_string(i) +
                    " is a zero quaternion (rotations are unit quaternions)");
    }
    return true;
  }

  bool sampler(const json& src, const std::string& where, GltfAnimationPath path, GltfAnimationSampler& s) {
    const int input = src.at("input").get<int>(), output = src.at("output").get<int>();
    if (!reserve(where, input, output) || !times(where, input, s.times) ||
        !values(where, output, path, s.interpolation, s.times.size(), s.values))
      return false;
    if (s.interpolation == GltfInterpolation::CubicSpline && s.times.size() < 2)
      return fail(where + ": CUBICSPLINE with " + std::to_string(s.times.size()) +
                  " keyframe (glTF requires at least 2)");
    s.read = true;
    return true;
  }

  bool animation(const json& src, size_t index) {
    const std::string where = "/animations/" + std::to_string(index);
    GltfAnimation anim;
    if (src.contains("name")) anim.name = src["name"].get<std::string>();
    const json& samplers = src.at("samplers");
    const json& channels = src.at("channels");
    anim.samplers.resize(samplers.size());
    // The path each sampler was read for: its output's type depends on it.
    std::vector<int> readFor(samplers.size(), -1);
    for (size_t i = 0; i < samplers.size(); ++i) {
      const std::string at = where + "/samplers/" + std::to_string(i);
      const std::string interpolation = samplers[i].value("interpolation", std::string("LINEAR"));
      if (interpolation == "LINEAR") anim.samplers[i].interpolation = GltfInterpolation::Linear;
      else if (interpolation == "STEP") anim.samplers[i].interpolation = GltfInterpolation::Step;
      else if (interpolation == "CUBICSPLINE") anim.samplers[i].interpolation = GltfInterpolation::CubicSpline;
      else
        return fail(at + "/interpolation: " + quotedText(interpolation) + " is not LINEAR, STEP or CUBICSPLINE");
    }
    size_t weights = 0, withoutNode = 0;
    for (size_t c = 0; c < channels.size(); ++c) {
      const json& ch = channels[c];
      const std::string at = where + "/channels/" + std::to_string(c);
      const int s = ch.at("sampler").get<int>();
      if (size_t(s) >= samplers.size())
        return fail(at + "/sampler: sampler " + std::to_string(s) + " does not exist (the animation has " +
                    std::to_string(samplers.size()) + ")");
      const json& target = ch.at("target");
      const std::string path = target.at("path").get<std::string>();
      GltfAnimationChannel channel;
      channel.sampler = s;
      if (path == "translation") channel.path = GltfAnimationPath::Translation;
      else if (path == "rotation") channel.path = GltfAnimationPath::Rotation;
      else if (path == "scale") channel.path = GltfAnimationPath::Scale;
      else if (path == "weights") {
        ++weights;
        continue;
      } else {
        return fail(at + "/target/path: " + quotedText(path) +
                    " is not translation, rotation, scale or weights");
      }
      // Without a node the target "MAY be defined by an extension" (glTF 2.0): none is read.
      if (!target.contains("node")) {
        ++withoutNode;
        continue;
      }
      channel.node = target["node"].get<int>();
      if (size_t(channel.node) >= out.nodes.size())
        return fail(at + "/target/node: node " + std::to_string(channel.node) + " does not exist (the file has " +
                    std::to_string(out.nodes.size()) + ")");
      for (size_t e = 0; e < anim.channels.size(); ++e)
        if (anim.channels[e].node == channel.node && anim.channels[e].path == channel.path)
          return fail(at + "/target: node " + std::to_string(channel.node) + " " + path +
                      " is animated twice in one animation (glTF forbids it)");
      const std::string samplerAt = where + "/samplers/" + std::to_string(s);
      const int kind = channel.path == GltfAnimationPath::Rotation ? 4 : 3;
      if (readFor[size_t(s)] >= 0 && readFor[size_t(s)] != kind)
        return fail(at + ": sampler " + std::to_string(s) + " animates " + path +
                    " here and a " + (kind == 4 ? "translation or scale" : "rotation") +
                    " in another channel: one output cannot be both");
      // A sampler's keyframes are checked once; each channel using it reserves its copy.
      if (readFor[size_t(s)] < 0) {
        if (!sampler(samplers[size_t(s)], samplerAt, channel.path, anim.samplers[size_t(s)])) return false;
        readFor[size_t(s)] = kind;
      } else if (!reserve(at, samplers[size_t(s)].at("input").get<int>(),
                          samplers[size_t(s)].at("output").get<int>())) {
        return false;
      }
      if (out.nodes[size_t(channel.node)].fromMatrix)
        out.warnings.push_back(file + ": " + at + "/target/node: node " + std::to_string(channel.node) +
                               " has a matrix, which glTF forbids on an animated node; it is played "
                               "on the matrix's translation, rotation and scale");
      anim.channels.push_back(channel);
    }
    const std::string named = anim.name.empty() ? where : where + " (" + quotedText(anim.name) + ")";
    if (weights > 0)
      out.warnings.push_back(file + ": " + named + ": " + std::to_string(weights) +
                             " weights channel(s) skipped (morph targets are not read)");
    if (withoutNode > 0)
      out.warnings.push_back(file + ": " + named + ": " + std::to_string(withoutNode) +
                             " channel(s) without a target node skipped (no extension that names "
                             "one is read)");
    out.animations.push_back(std::move(anim));
    return true;
  }
};

}  // namespace

bool convertAnimations(const tinygltf::Model& model, const json& doc, const std::string& file, GltfModel& out,
                       std::string& error) {
  const auto animations = doc.find("animations");
  if (animations == doc.end()) return true;
  AnimationReader reader{model, file, out, error};
  for (size_t i = 0; i < animations->size(); ++i)
    if (!reader.animation((*animations)[i], i)) return false;
  return true;
}

}  // namespace td::gltf
