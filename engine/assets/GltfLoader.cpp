#include "GltfLoader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include "GltfTinygltf.h"

#include "GltfAccessors.h"
#include "GltfAnimations.h"
#include "GltfMeshes.h"
#include "GltfSchema.h"
#include "core/ErrorId.h"
#include "core/InputLimits.h"
#include "core/MappedFile.h"
#include "core/PathConfinement.h"
#include "core/QuotedText.h"

namespace td {

namespace {

namespace fs = std::filesystem;

// The extensions whose data this loader reads; a file requiring any other is refused.
// KHR_mesh_quantization only widens the component types attributes may use, and every type
// is decoded (GltfAccessors.h).
const char* const kSupportedExtensions[] = {"KHR_texture_transform",
                                            "KHR_materials_emissive_strength",
                                            "KHR_materials_unlit", "KHR_mesh_quantization"};

bool supported(const std::string& name) {
  for (const char* s : kSupportedExtensions)
    if (name == s) return true;
  return false;
}

std::string oneLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (size_t i = 0; (i = text.find('\n', i)) != std::string::npos;) text.replace(i, 1, "; ");
  return text;
}

// URIs are percent-encoded (glTF 2.0, 2.8); tinygltf decodes buffer URIs itself, image URIs
// are left to the caller when it reads no external images.
std::string percentDecoded(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    const auto hex = [](char c) {
      return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10
                                          : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
    };
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      out += char(hex(uri[i + 1]) * 16 + hex(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

bool isDataUri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

std::string resolved(const std::string& folder, const std::string& uri) {
  return uri.empty() || uri[0] == '/' || folder.empty() ? uri : folder + "/" + uri;
}

// tinygltf reaches the file system only through these: reads go through MappedFile (regular
// files, the size limit) inside the model's folder, and nothing is ever written.
struct FileAccess {
  std::string folder;
  const PathConfinement* confinement = nullptr;
  std::string error;  // the last refusal, with its id, for the message
};

bool accessExists(const std::string& path, void* user) {
  const auto* access = static_cast<const FileAccess*>(user);
  // tinygltf also looks in the working directory ("./NAME"): a model's files are in its folder.
  if (!access->folder.empty() && path.rfind(access->folder + "/", 0) != 0) return false;
  std::error_code ec;
  return fs::exists(path, ec);
}

std::string accessExpand(const std::string& path, void*) { return path; }

bool accessRead(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                void* user) {
  auto* access = static_cast<FileAccess*>(user);
  std::string why;
  if (!access->confinement->allows(path, why)) {
    access->error = why;
    *err = why;
    return false;
  }
  const std::shared_ptr<const MappedFile> file =
      MappedFile::open(path, why, false, &InputLimits::gltfFileBytes);
  if (!file) {
    access->error = why;
    *err = why;
    return false;
  }
  out->assign(file->data(), file->data() + file->size());
  return true;
}

bool accessWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  *err = "the glTF loader writes no files";
  return false;
}

// Images stay encoded: a data: URI's decoded bytes are kept; a bufferView's are copied later,
// once its range is checked (tinygltf passes them unchecked).
bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  if (image->bufferView < 0 && bytes && size > 0) image->image.assign(bytes, bytes + size);
  return true;
}

// tinygltf and its JSON parser recurse into nested values (extras), so the nesting is
// bounded before either sees the text.
bool jsonDepthWithin(const char* text, size_t size, int64_t limit, int64_t& reached) {
  int64_t depth = 0;
  bool inString = false;
  for (size_t i = 0; i < size; ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') ++i;
      else if (c == '"') inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) {
        reached = depth;
        return false;
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return true;
}

uint32_t le32(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

constexpr uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;     // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;      // "BIN\0"

// The GLB layout (glTF 2.0, 4.4) checked against the real bytes: the header's length and
// every chunk inside the file. `length` gets the GLB's own length (trailing bytes ignored).
bool checkGlb(const uint8_t* data, size_t size, std::string& why, uint32_t& length) {
  if (size < 12) {
    why = "truncated GLB: " + std::to_string(size) + " bytes, its header is 12";
    return false;
  }
  const uint32_t version = le32(data + 4);
  length = le32(data + 8);
  if (version != 2) {
    why = "GLB version " + std::to_string(version) + " (only 2 is read)";
    return false;
  }
  if (length > size) {
    why = "truncated GLB: its header says " + std::to_string(length) + " bytes, the file has " +
          std::to_string(size);
    return false;
  }
  size_t at = 12;
  for (int chunk = 0; at < length; ++chunk) {
    if (length - at < 8) {
      why = "truncated GLB: chunk " + std::to_string(chunk) + "'s header at byte " +
            std::to_string(at) + " runs past its length " + std::to_string(length);
      return false;
    }
    const uint32_t chunkLength = le32(data + at), type = le32(data + at + 4);
    if (chunkLength > length - at - 8) {
      why = "truncated GLB: chunk " + std::to_string(chunk) + " (" + std::to_string(chunkLength) +
            " bytes at byte " + std::to_string(at + 8) + ") runs past its length " +
            std::to_string(length);
      return false;
    }
    if (chunk == 0 && (type != kChunkJson || chunkLength == 0)) {
      why = "GLB: the first chunk is not a JSON chunk";
      return false;
    }
    if (chunk == 1 && type != kChunkBin) {
      why = "GLB: the second chunk is not a BIN chunk";
      return false;
    }
    at += 8 + size_t(chunkLength);
  }
  if (at == 12) {
    why = "truncated GLB: no JSON chunk";
    return false;
  }
  return true;
}

struct Reader {
  const std::string& file;
  std::string folder;
  const GltfLoadOptions& options;
  PathConfinement confinement;
  GltfModel& out;
  std::string& error;
  nlohmann::json doc;  // the JSON, kept by precheck: animations are read from it

  bool fail(const std::string& why, ErrorId id = ErrorId::GltfInvalid) {
    error = withErrorId(id, file + ": " + why);
    return false;
  }
  void warn(const std::string& text) { out.warnings.push_back(file + ": " + text); }

  // Checks on the JSON tinygltf does not make, or not in time: required extensions come first
  // (a Draco file's other errors would hide the real cause), then the types of the fields read
  // (GltfSchema.h); buffer files must exist inside the folder, and a buffer must have bytes
  // (tinygltf indexes an empty one).
  bool precheck(const char* text, size_t size) {
    doc = nlohmann::json::parse(text, text + size, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) return true;  // tinygltf names the syntax error
    const auto required = doc.find("extensionsRequired");
    if (required != doc.end() && required->is_array())
      for (size_t i = 0; i < required->size(); ++i) {
        const nlohmann::json& name = (*required)[i];
        if (name.is_string() && !supported(name.get<std::string>()))
          return fail("/extensionsRequired/" + std::to_string(i) + ": requires extension " +
                          name.get<std::string>() + ", which this build does not support",
                      ErrorId::GltfUnsupported);
      }
    std::string why;
    if (!gltf::checkJsonTypes(doc, why)) return fail(why);
    const auto buffers = doc.find("buffers");
    if (buffers == doc.end()) return true;
    for (size_t i = 0; i < buffers->size(); ++i) {
      const nlohmann::json& buffer = (*buffers)[i];
      const std::string where = "/buffers/" + std::to_string(i);
      const auto length = buffer.find("byteLength");
      if (length != buffer.end() && !(length->get<double>() >= 1))
        return fail(where + ": byteLength " + length->dump() + " (glTF requires at least 1)");
      const auto uri = buffer.find("uri");
      if (uri == buffer.end() || isDataUri(uri->get<std::string>())) continue;
      const std::string path = resolved(folder, percentDecoded(uri->get<std::string>()));
      if (!confinement.allows(path, why)) return fail(where + ": buffer " + why);
      std::error_code ec;
      if (!fs::is_regular_file(path, ec))
        return fail(where + ": buffer file " + quotedText(path) + " not found",
                    ErrorId::FileNotFound);
    }
    return true;
  }

  template <typename Info>
  bool textureRef(const Info& info, const std::string& where, GltfTextureRef& ref) {
    if (info.index < 0) return true;
    if (size_t(info.index) >= out.textures.size())
      return fail(where + ": texture " + std::to_string(info.index) + " does not exist");
    if (info.texCoord < 0) return fail(where + ": texCoord " + std::to_string(info.texCoord));
    ref.texture = info.index;
    ref.texCoord = info.texCoord;
    const auto ext = info.extensions.find("KHR_texture_transform");
    if (ext == info.extensions.end()) return true;
    const tinygltf::Value& t = ext->second;
    ref.transform.present = true;
    const auto vec2 = [&](const char* key, glm::vec2& v) {
      if (!t.Has(key)) return true;
      const tinygltf::Value& a = t.Get(key);
      if (!a.IsArray() || a.ArrayLen() != 2 || !a.Get(0).IsNumber() || !a.Get(1).IsNumber())
        return fail(where + "/extensions/KHR_texture_transform/" + key + ": not 2 numbers");
      v = {float(a.Get(0).GetNumberAsDouble()), float(a.Get(1).GetNumberAsDouble())};
      return true;
    };
    if (!vec2("offset", ref.transform.offset) || !vec2("scale", ref.transform.scale)) return false;
    if (t.Has("rotation") && t.Get("rotation").IsNumber())
      ref.transform.rotation = float(t.Get("rotation").GetNumberAsDouble());
    if (t.Has("texCoord") && t.Get("texCoord").IsInt() && t.Get("texCoord").GetNumberAsInt() >= 0)
      ref.texCoord = t.Get("texCoord").GetNumberAsInt();
    return true;
  }

  bool factor(const std::vector<double>& values, size_t n, const std::string& where, float* dst) {
    if (values.size() != n)
      return fail(where + ": " + std::to_string(values.size()) + " numbers, " + std::to_string(n) +
                  " expected");
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(values[i])) return fail(where + ": not finite");
      dst[i] = float(values[i]);
    }
    return true;
  }

  bool materials(const tinygltf::Model& model) {
    for (size_t i = 0; i < model.materials.size(); ++i) {
      const tinygltf::Material& m = model.materials[i];
      const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
      const std::string where = "/materials/" + std::to_string(i);
      GltfMaterial g;
      g.name = m.name;
      if (!factor(pbr.baseColorFactor, 4, where + "/pbrMetallicRoughness/baseColorFactor",
                  glm::value_ptr(g.baseColorFactor)) ||
          !factor(m.emissiveFactor, 3, where + "/emissiveFactor", glm::value_ptr(g.emissiveFactor)) ||
          !textureRef(pbr.baseColorTexture, where + "/pbrMetallicRoughness/baseColorTexture",
                      g.baseColorTexture) ||
          !textureRef(pbr.metallicRoughnessTexture,
                      where + "/pbrMetallicRoughness/metallicRoughnessTexture",
                      g.metallicRoughnessTexture) ||
          !textureRef(m.normalTexture, where + "/normalTexture", g.normalTexture) ||
          !textureRef(m.occlusionTexture, where + "/occlusionTexture", g.occlusionTexture) ||
          !textureRef(m.emissiveTexture, where + "/emissiveTexture", g.emissiveTexture))
        return false;
      g.metallicFactor = float(pbr.metallicFactor);
      g.roughnessFactor = float(pbr.roughnessFactor);
      g.normalScale = float(m.normalTexture.scale);
      g.occlusionStrength = float(m.occlusionTexture.strength);
      g.alphaCutoff = float(m.alphaCutoff);
      g.doubleSided = m.doubleSided;
      if (m.alphaMode == "MASK") g.alphaMode = GltfAlphaMode::Mask;
      else if (m.alphaMode == "BLEND") g.alphaMode = GltfAlphaMode::Blend;
      else if (m.alphaMode != "OPAQUE" && !m.alphaMode.empty())
        warn(where + "/alphaMode: " + quotedText(m.alphaMode) + " is not OPAQUE, MASK or BLEND; "
             "OPAQUE is used");
      const auto strength = m.extensions.find("KHR_materials_emissive_strength");
      if (strength != m.extensions.end() && strength->second.Has("emissiveStrength")) {
        const tinygltf::Value& v = strength->second.Get("emissiveStrength");
        if (!v.IsNumber() || !(v.GetNumberAsDouble() >= 0) || !std::isfinite(v.GetNumberAsDouble()))
          return fail(where + "/extensions/KHR_materials_emissive_strength/emissiveStrength: "
                      "not a finite number of at least 0");
        g.emissiveStrength = float(v.GetNumberAsDouble());
      }
      g.unlit = m.extensions.count("KHR_materials_unlit") != 0;
      out.materials.push_back(g);
    }
    return true;
  }

  bool images(const tinygltf::Model& model) {
    for (size_t i = 0; i < model.images.size(); ++i) {
      const tinygltf::Image& im = model.images[i];
      const std::string where = "/images/" + std::to_string(i);
      GltfImage g;
      g.name = im.name;
      g.mimeType = im.mimeType;
      if (im.bufferView >= 0) {
        const uint8_t* data = nullptr;
        size_t size = 0;
        std::string why;
        if (!gltf::bufferViewBytes(model, im.bufferView, data, size, why))
          return fail(where + ": bufferView " + std::to_string(im.bufferView) + ": " + why);
        g.bytes.assign(data, data + size);
      } else if (!im.image.empty()) {
        g.bytes = im.image;  // a data: URI, decoded by tinygltf
      } else {
        g.path = resolved(folder, percentDecoded(im.uri));
        std::string why;
        std::error_code ec;
        if (!confinement.allows(g.path, why)) {
          g.found = false;
          warn(where + ": image " + why + " (the placeholder is used)");
        } else if (!fs::is_regular_file(g.path, ec)) {
          g.found = false;
          warn(where + ": image " + quotedText(g.path) + " not found (the placeholder is used)");
        }
      }
      out.images.push_back(std::move(g));
    }
    for (size_t i = 0; i < model.samplers.size(); ++i) {
      const tinygltf::Sampler& s = model.samplers[i];
      out.samplers.push_back({s.magFilter, s.minFilter, s.wrapS, s.wrapT});
    }
    for (size_t i = 0; i < model.textures.size(); ++i) {
      const tinygltf::Texture& t = model.textures[i];
      const std::string where = "/textures/" + std::to_string(i);
      if (t.source >= 0 && size_t(t.source) >= out.images.size())
        return fail(where + ": source " + std::to_string(t.source) + " does not exist");
      if (t.sampler >= 0 && size_t(t.sampler) >= out.samplers.size())
        return fail(where + ": sampler " + std::to_string(t.sampler) + " does not exist");
      if (t.source < 0) warn(where + ": no source image (the placeholder is used)");
      out.textures.push_back({t.source, t.sampler});
    }
    return true;
  }

  void cameras(const tinygltf::Model& model) {
    for (size_t i = 0; i < model.cameras.size(); ++i) {
      const tinygltf::Camera& c = model.cameras[i];
      GltfCamera g;
      g.name = c.name;
      g.orthographic = c.type == "orthographic";
      if (g.orthographic) {
        g.xmag = float(c.orthographic.xmag);
        g.ymag = float(c.orthographic.ymag);
        g.znear = float(c.orthographic.znear);
        g.zfar = float(c.orthographic.zfar);
      } else {
        g.yfov = float(c.perspective.yfov);
        g.aspectRatio = float(c.perspective.aspectRatio);
        g.znear = float(c.perspective.znear);
        g.zfar = float(c.perspective.zfar);
        if (!(g.yfov > 0.0f && g.yfov < 3.14159f) || !(g.znear > 0.0f) ||
            !(g.zfar == 0.0f || g.zfar > g.znear))
          warn("/cameras/" + std::to_string(i) + ": yfov, znear or zfar out of range (yfov " +
               std::to_string(g.yfov) + ", znear " + std::to_string(g.znear) + ", zfar " +
               std::to_string(g.zfar) + ")");
      }
      out.cameras.push_back(g);
    }
  }

  bool nodes(const tinygltf::Model& model) {
    const size_t n = model.nodes.size();
    out.nodes.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const tinygltf::Node& src = model.nodes[i];
      GltfNode& node = out.nodes[i];
      const std::string where = "/nodes/" + std::to_string(i);
      node.name = src.name;
      if (src.mesh >= 0 && size_t(src.mesh) >= model.meshes.size())
        return fail(where + ": mesh " + std::to_string(src.mesh) + " does not exist");
      if (src.camera >= 0 && size_t(src.camera) >= model.cameras.size())
        return fail(where + ": camera " + std::to_string(src.camera) + " does not exist");
      node.mesh = src.mesh;
      node.camera = src.camera;
      if (!src.matrix.empty()) {
        float m[16];
        if (!factor(src.matrix, 16, where + "/matrix", m)) return false;
        node.local = glm::make_mat4(m);  // both column-major
        node.fromMatrix = true;
      } else {
        float t[3] = {0, 0, 0}, r[4] = {0, 0, 0, 1}, s[3] = {1, 1, 1};
        if ((!src.translation.empty() && !factor(src.translation, 3, where + "/translation", t)) ||
            (!src.rotation.empty() && !factor(src.rotation, 4, where + "/rotation", r)) ||
            (!src.scale.empty() && !factor(src.scale, 3, where + "/scale", s)))
          return false;
        const glm::quat q(r[3], r[0], r[1], r[2]);  // glTF stores x, y, z, w
        const float len = glm::length(q);
        const glm::mat4 rotation = len > 0.0f ? glm::mat4_cast(q / len) : glm::mat4(1.0f);
        node.local = glm::translate(glm::mat4(1.0f), glm::vec3(t[0], t[1], t[2])) * rotation *
                     glm::scale(glm::mat4(1.0f), glm::vec3(s[0], s[1], s[2]));
      }
      for (size_t c = 0; c < src.children.size(); ++c) {
        const int child = src.children[c];
        const std::string at = where + "/children/" + std::to_string(c);
        if (child < 0 || size_t(child) >= n)
          return fail(at + ": node " + std::to_string(child) + " does not exist");
        if (size_t(child) == i) return fail(at + ": node " + std::to_string(i) + " is its own child");
        GltfNode& target = out.nodes[size_t(child)];
        if (target.parent >= 0)
          return fail(at + ": node " + std::to_string(child) + " has two parents (nodes " +
                      std::to_string(target.parent) + " and " + std::to_string(i) + ")");
        target.parent = int(i);
        node.children.push_back(child);
      }
    }
    // Every node has one parent at most, so a chain longer than the node count is a cycle.
    for (size_t i = 0; i < n; ++i) {
      size_t steps = 0;
      for (int p = out.nodes[i].parent; p >= 0; p = out.nodes[size_t(p)].parent)
        if (++steps > n || size_t(p) == i)
          return fail("/nodes/" + std::to_string(i) + ": node " + std::to_string(i) +
                      " is its own ancestor (a cycle through its children)");
    }
    return true;
  }

  bool scenes(const tinygltf::Model& model) {
    if (model.scenes.empty()) {
      for (size_t i = 0; i < out.nodes.size(); ++i)
        if (out.nodes[i].parent < 0) out.sceneRoots.push_back(int(i));
      return true;
    }
    const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (size_t(scene) >= model.scenes.size())
      return fail("/scene: scene " + std::to_string(scene) + " does not exist");
    const std::vector<int>& roots = model.scenes[size_t(scene)].nodes;
    for (size_t i = 0; i < roots.size(); ++i) {
      const std::string where = "/scenes/" + std::to_string(scene) + "/nodes/" + std::to_string(i);
      if (roots[i] < 0 || size_t(roots[i]) >= out.nodes.size())
        return fail(where + ": node " + std::to_string(roots[i]) + " does not exist");
      if (out.nodes[size_t(roots[i])].parent >= 0)
        return fail(where + ": node " + std::to_string(roots[i]) + " is not a root (its parent is node " +
                    std::to_string(out.nodes[size_t(roots[i])].parent) + ")");
      out.sceneRoots.push_back(roots[i]);
    }
    return true;
  }

  bool convert(const tinygltf::Model& model) {
    if (model.asset.version.rfind("2.", 0) != 0)
      return fail("/asset/version: " + quotedText(model.asset.version) +
                  " is not glTF 2.x (only glTF 2.0 is read)");
    for (size_t i = 0; i < model.extensionsUsed.size(); ++i)
      if (!supported(model.extensionsUsed[i]))
        warn("/extensionsUsed/" + std::to_string(i) + ": extension " + model.extensionsUsed[i] +
             " is not read (what it adds is ignored)");
    if (!model.skins.empty()) warn("/skins: skins are not read (meshes draw in their bind pose)");
    if (!images(model) || !materials(model)) return false;
    cameras(model);
    return nodes(model) && scenes(model) && gltf::convertMeshes(model, file, options, out, error) &&
           gltf::convertAnimations(model, doc, file, out, error);
  }
};

}  // namespace

float GltfAnimation::duration() const {
  float last = 0.0f;
  for (const GltfAnimationChannel& c : channels)
    if (c.sampler >= 0 && size_t(c.sampler) < samplers.size() && !samplers[size_t(c.sampler)].times.empty())
      last = std::max(last, samplers[size_t(c.sampler)].times.back());
  return last;
}

glm::mat4 GltfModel::worldMatrix(int node) const {
  glm::mat4 m(1.0f);
  // Bounded by the node count: the loader refuses cycles, this guards a model built by hand.
  for (size_t steps = 0; node >= 0 && size_t(node) < nodes.size() && steps <= nodes.size();
       ++steps) {
    m = nodes[size_t(node)].local * m;
    node = nodes[size_t(node)].parent;
  }
  return m;
}

bool loadGltfFromMemory(const uint8_t* data, size_t size, const std::string& path,
                        GltfModel& out, std::string& error, const GltfLoadOptions& options) {
  out = GltfModel{};
  const std::string folder = fs::path(path).parent_path().string();
  Reader reader{path, folder, options,
                PathConfinement(folder, options.allowOutsidePaths), out, error, {}};
  const bool glb = size >= 4 && le32(data) == kGlbMagic;
  const char* json = reinterpret_cast<const char*>(data);
  size_t jsonSize = size;
  uint32_t glbLength = 0;
  if (glb) {
    std::string why;
    if (!checkGlb(data, size, why, glbLength)) return reader.fail(why);
    json = reinterpret_cast<const char*>(data + 20);
    jsonSize = le32(data + 12);
  }
  if (size > UINT32_MAX)  // tinygltf takes lengths as unsigned int
    return reader.fail("over 4 GiB, more than tinygltf reads", ErrorId::InputLimit);
  int64_t depth = 0;
  const int64_t depthLimit = inputLimits().jsonDepth;
  if (!jsonDepthWithin(json, jsonSize, depthLimit, depth))
    return reader.fail("JSON nested " + std::to_string(depth) + " deep, " +
                           overLimit(&InputLimits::jsonDepth),
                       ErrorId::JsonSyntax);
  if (!reader.precheck(json, jsonSize)) return false;

  FileAccess access;
  access.folder = folder;
  access.confinement = &reader.confinement;
  tinygltf::TinyGLTF parser;
  parser.SetImageLoader(keepEncodedImage, nullptr);
  parser.SetFsCallbacks({accessExists, accessExpand, accessRead, accessWrite, &access});
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  try {
    ok = glb ? parser.LoadBinaryFromMemory(&model, &err, &warn, data, glbLength, folder)
             : parser.LoadASCIIFromString(&model, &err, &warn, json, unsigned(jsonSize), folder);
  } catch (const std::exception& e) {
    // tinygltf indexes some vectors with .at(); a file that makes one throw is invalid.
    ok = false;
    err = std::string("tinygltf: ") + e.what();
  }
  if (!ok) {
    if (!access.error.empty()) {
      error = path + ": " + access.error;
      if (errorIdOf(error) == ErrorId::None) error = withErrorId(ErrorId::GltfInvalid, error);
      return false;
    }
    return reader.fail(oneLine(err.empty() ? "tinygltf refused it without a reason" : err));
  }
  for (size_t at = 0, next; at < warn.size(); at = next + 1) {
    next = warn.find('\n', at);
    if (next == std::string::npos) next = warn.size();
    if (next > at) reader.warn("tinygltf: " + warn.substr(at, next - at));
  }
  if (!reader.convert(model)) {
    const std::string kept = error;
    out = GltfModel{};
    error = kept;
    return false;
  }
  return true;
}

bool loadGltf(const std::string& path, GltfModel& out, std::string& error,
              const GltfLoadOptions& options) {
  const std::shared_ptr<const MappedFile> file =
      MappedFile::open(path, error, true, &InputLimits::gltfFileBytes);
  if (!file) {
    out = GltfModel{};
    return false;
  }
  return loadGltfFromMemory(file->data(), file->size(), path, out, error, options);
}

}  // namespace td
