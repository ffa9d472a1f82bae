#include "GltfSchema.h"

#include <cmath>
#include <initializer_list>

namespace td::gltf {

namespace {

using nlohmann::json;

// What a field holds. Every integer the loader reads from glTF is an index, a count, an
// offset or an enum, so Index is a JSON integer from 0 to 2^31 - 1 (the loader's sizes are
// bounded far below that by file.gltf-bytes).
enum class Kind { Index, Number, String, Bool, Object, Indices, Numbers, Strings };

struct Field {
  const char* name;
  Kind kind;
};

const char* describe(Kind kind) {
  switch (kind) {
    case Kind::Index: return "an integer from 0 to 2147483647";
    case Kind::Number: return "a number";
    case Kind::String: return "a string";
    case Kind::Bool: return "true or false";
    case Kind::Object: return "an object";
    case Kind::Indices: return "an array of integers from 0 to 2147483647";
    case Kind::Numbers: return "an array of numbers";
    case Kind::Strings: return "an array of strings";
  }
  return "";
}

// JSON integers only: tinygltf reads 3.0 as no integer at all (an optional field written so
// would vanish), and casts to int, so 2^32 + 1 would read as 1.
bool isIndex(const json& v) {
  if (v.is_number_unsigned()) return v.get<uint64_t>() <= 2147483647u;
  return v.is_number_integer() && v.get<int64_t>() >= 0 && v.get<int64_t>() <= 2147483647;
}

bool fits(const json& v, Kind kind) {
  const auto all = [&](auto test) {
    if (!v.is_array()) return false;
    for (const json& e : v)
      if (!test(e)) return false;
    return true;
  };
  switch (kind) {
    case Kind::Index: return isIndex(v);
    case Kind::Number: return v.is_number();
    case Kind::String: return v.is_string();
    case Kind::Bool: return v.is_boolean();
    case Kind::Object: return v.is_object();
    case Kind::Indices: return all(isIndex);
    case Kind::Numbers: return all([](const json& e) { return e.is_number(); });
    case Kind::Strings: return all([](const json& e) { return e.is_string(); });
  }
  return false;
}

// Checks the fields `object` has (absent ones are the loader's business) against `fields`.
bool check(const json& object, const std::string& where, std::initializer_list<Field> fields,
           std::string& why) {
  if (!object.is_object()) {
    why = where + ": not an object";
    return false;
  }
  for (const Field& f : fields) {
    const auto it = object.find(f.name);
    if (it != object.end() && !fits(*it, f.kind)) {
      why = where + "/" + f.name + ": " + it->dump().substr(0, 40) + " where " + describe(f.kind) +
            " is expected";
      return false;
    }
  }
  return true;
}

// Each element of array `name` (when present, it must be an array of objects) through `each`.
template <typename Each>
bool forEach(const json& parent, const std::string& where, const char* name, std::string& why,
             Each each) {
  const auto it = parent.find(name);
  if (it == parent.end()) return true;
  if (!it->is_array()) {
    why = where + "/" + name + ": not an array";
    return false;
  }
  for (size_t i = 0; i < it->size(); ++i)
    if (!each((*it)[i], where + "/" + name + "/" + std::to_string(i))) return false;
  return true;
}

bool textureInfo(const json& material, const std::string& where, const char* name,
                 std::string& why) {
  const auto it = material.find(name);
  return it == material.end() ||
         check(*it, where + "/" + name,
               {{"index", Kind::Index}, {"texCoord", Kind::Index}, {"scale", Kind::Number},
                {"strength", Kind::Number}, {"extensions", Kind::Object}},
               why);
}

}  // namespace

bool checkJsonTypes(const json& doc, std::string& why) {
  if (!check(doc, "",
             {{"scene", Kind::Index}, {"extensionsUsed", Kind::Strings},
              {"extensionsRequired", Kind::Strings}, {"asset", Kind::Object}},
             why))
    return false;
  const auto node = [&](const json& o, const std::string& at) {
    return check(o, at,
                 {{"children", Kind::Indices}, {"mesh", Kind::Index}, {"camera", Kind::Index},
                  {"matrix", Kind::Numbers}, {"translation", Kind::Numbers},
                  {"rotation", Kind::Numbers}, {"scale", Kind::Numbers}, {"name", Kind::String}},
                 why);
  };
  const auto accessor = [&](const json& o, const std::string& at) {
    return check(o, at,
                 {{"bufferView", Kind::Index}, {"byteOffset", Kind::Index},
                  {"componentType", Kind::Index}, {"count", Kind::Index}, {"type", Kind::String},
                  {"normalized", Kind::Bool}, {"sparse", Kind::Object}},
                 why);
  };
  const auto view = [&](const json& o, const std::string& at) {
    return check(o, at,
                 {{"buffer", Kind::Index}, {"byteOffset", Kind::Index},
                  {"byteLength", Kind::Index}, {"byteStride", Kind::Index}},
                 why);
  };
  const auto buffer = [&](const json& o, const std::string& at) {
    return check(o, at, {{"byteLength", Kind::Index}, {"uri", Kind::String}}, why);
  };
  const auto primitive = [&](const json& o, const std::string& at) {
    if (!check(o, at,
               {{"attributes", Kind::Object}, {"indices", Kind::Index}, {"material", Kind::Index},
                {"mode", Kind::Index}},
               why))
      return false;
    const auto attributes = o.find("attributes");
    if (attributes == o.end()) return true;
    for (auto it = attributes->begin(); it != attributes->end(); ++it)
      if (!isIndex(it.value())) {
        why = at + "/attributes/" + it.key() + ": " + it.value().dump().substr(0, 40) +
              " where an accessor index is expected";
        return false;
      }
    return true;
  };
  const auto mesh = [&](const json& o, const std::string& at) {
    return check(o, at, {{"name", Kind::String}}, why) &&
           forEach(o, at, "primitives", why, primitive);
  };
  const auto material = [&](const json& o, const std::string& at) {
    if (!check(o, at,
               {{"name", Kind::String}, {"pbrMetallicRoughness", Kind::Object},
                {"emissiveFactor", Kind::Numbers}, {"alphaMode", Kind::String},
                {"alphaCutoff", Kind::Number}, {"doubleSided", Kind::Bool},
                {"extensions", Kind::Object}},
               why) ||
        !textureInfo(o, at, "normalTexture", why) || !textureInfo(o, at, "occlusionTexture", why) ||
        !textureInfo(o, at, "emissiveTexture", why))
      return false;
    const auto pbr = o.find("pbrMetallicRoughness");
    if (pbr == o.end()) return true;
    const std::string p = at + "/pbrMetallicRoughness";
    return check(*pbr, p,
                 {{"baseColorFactor", Kind::Numbers}, {"metallicFactor", Kind::Number},
                  {"roughnessFactor", Kind::Number}},
                 why) &&
           textureInfo(*pbr, p, "baseColorTexture", why) &&
           textureInfo(*pbr, p, "metallicRoughnessTexture", why);
  };
  const auto texture = [&](const json& o, const std::string& at) {
    return check(o, at, {{"source", Kind::Index}, {"sampler", Kind::Index}}, why);
  };
  const auto image = [&](const json& o, const std::string& at) {
    return check(o, at,
                 {{"uri", Kind::String}, {"bufferView", Kind::Index}, {"mimeType", Kind::String}},
                 why);
  };
  const auto sampler = [&](const json& o, const std::string& at) {
    return check(o, at,
                 {{"magFilter", Kind::Index}, {"minFilter", Kind::Index}, {"wrapS", Kind::Index},
                  {"wrapT", Kind::Index}},
                 why);
  };
  const auto camera = [&](const json& o, const std::string& at) {
    return check(o, at,
                 {{"type", Kind::String}, {"perspective", Kind::Object},
                  {"orthographic", Kind::Object}},
                 why);
  };
  const auto scene = [&](const json& o, const std::string& at) {
    return check(o, at, {{"nodes", Kind::Indices}}, why);
  };
  // Animations are read from this JSON (GltfAnimations.h), so the fields glTF requires are
  // checked here too: tinygltf 2.7 drops a channel without target.node silently, which would
  // renumber the channels after it.
  const auto required = [&](const json& o, const std::string& at, std::initializer_list<const char*> names) {
    for (const char* name : names)
      if (o.find(name) == o.end()) {
        why = at + ": no " + name + " (glTF requires it)";
        return false;
      }
    return true;
  };
  const auto animationSampler = [&](const json& o, const std::string& at) {
    return check(o, at,
                 {{"input", Kind::Index}, {"output", Kind::Index}, {"interpolation", Kind::String}},
                 why) &&
           required(o, at, {"input", "output"});
  };
  const auto channel = [&](const json& o, const std::string& at) {
    if (!check(o, at, {{"sampler", Kind::Index}, {"target", Kind::Object}}, why) ||
        !required(o, at, {"sampler", "target"}))
      return false;
    const json& target = o.at("target");
    return check(target, at + "/target", {{"node", Kind::Index}, {"path", Kind::String}}, why) &&
           required(target, at + "/target", {"path"});
  };
  const auto animation = [&](const json& o, const std::string& at) {
    return check(o, at, {{"name", Kind::String}}, why) && required(o, at, {"channels", "samplers"}) &&
           forEach(o, at, "samplers", why, animationSampler) && forEach(o, at, "channels", why, channel);
  };
  return forEach(doc, "", "nodes", why, node) && forEach(doc, "", "animations", why, animation) && forEach(doc, "", "accessors", why, accessor) &&
         forEach(doc, "", "bufferViews", why, view) && forEach(doc, "", "buffers", why, buffer) &&
         forEach(doc, "", "meshes", why, mesh) && forEach(doc, "", "materials", why, material) &&
         forEach(doc, "", "textures", why, texture) && forEach(doc, "", "images", why, image) &&
         forEach(doc, "", "samplers", why, sampler) && forEach(doc, "", "cameras", why, camera) &&
         forEach(doc, "", "scenes", why, scene);
}

}  // namespace td::gltf
