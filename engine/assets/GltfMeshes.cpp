#include "GltfMeshes.h"

#include <cmath>

#include "GltfTinygltf.h"

#include "GltfAccessors.h"
#include "Tangents.h"
#include "core/ErrorId.h"
#include "core/InputLimits.h"
#include "core/QuotedText.h"

namespace td::gltf {

namespace {

const char* modeName(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS: return "POINTS";
    case TINYGLTF_MODE_LINE: return "LINES";
    case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
    case TINYGLTF_MODE_TRIANGLES: return "TRIANGLES";
    case TINYGLTF_MODE_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_FAN: return "TRIANGLE_FAN";
    default: return "an unknown mode";
  }
}

// The triangle list of a strip or fan, in the glTF specification's vertex order (3.7.2.1):
// strip triangle i is {v_i, v_(i+1+i%2), v_(i+2-i%2)}, so odd triangles keep the first one's
// winding; fan triangle i is {v_(i+1), v_(i+2), v_0}. Triangles with two equal indices are
// dropped (strips use them to restart).
std::vector<uint32_t> triangleList(const std::vector<uint32_t>& in, int mode, size_t& dropped) {
  std::vector<uint32_t> out;
  const auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
    if (a == b || b == c || a == c) {
      ++dropped;
      return;
    }
    out.insert(out.end(), {a, b, c});
  };
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    out.reserve(in.size() - in.size() % 3);
    for (size_t i = 0; i + 2 < in.size(); i += 3) add(in[i], in[i + 1], in[i + 2]);
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (size_t i = 0; i + 2 < in.size(); ++i)
      add(in[i], in[i + 1 + i % 2], in[i + 2 - i % 2]);
  } else {
    for (size_t i = 0; i + 2 < in.size(); ++i) add(in[i + 1], in[i + 2], in[0]);
  }
  return out;
}

// Smooth normals where the file has none: each triangle's normal, weighted by its area (the
// cross product's length is twice the area), summed at its corners and normalized, as the
// OBJ loader does for vertices without a normal. A vertex no triangle with area touches
// gets +Y, the OBJ loader's fallback.
void generateNormals(MeshShape& shape) {
  std::vector<glm::vec3> sum(shape.vertices.size(), glm::vec3(0.0f));
  for (size_t i = 0; i + 2 < shape.indices.size(); i += 3) {
    const uint32_t a = shape.indices[i], b = shape.indices[i + 1], c = shape.indices[i + 2];
    const glm::vec3 pa = shape.vertices[a].position;
    const glm::vec3 n = glm::cross(shape.vertices[b].position - pa, shape.vertices[c].position - pa);
    sum[a] += n;
    sum[b] += n;
    sum[c] += n;
  }
  for (size_t v = 0; v < sum.size(); ++v) {
    const float len = glm::length(sum[v]);
    shape.vertices[v].normal = len > 0.0f && std::isfinite(len) ? sum[v] / len : glm::vec3(0, 1, 0);
  }
}

bool usableNormal(const glm::vec3& n) {
  const float len = glm::length(n);
  return std::isfinite(len) && len > 1e-6f;
}

struct PrimitiveReader {
  const tinygltf::Model& model;
  const std::string& file;
  const GltfLoadOptions& options;
  GltfModel& out;
  std::string& error;
  size_t totalVertices = 0;

  bool fail(const std::string& why) {
    error = withErrorId(ErrorId::GltfInvalid, file + ": " + why);
    return false;
  }
  void warn(const std::string& text) { out.warnings.push_back(file + ": " + text); }

  int attribute(const tinygltf::Primitive& p, const char* name) const {
    const auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
  }

  // Reads attribute `name` (whose count must be the vertex count) into `values`.
  bool read(const tinygltf::Primitive& p, const std::string& where, const char* name,
            const std::vector<int>& allowed, size_t vertexCount, std::vector<float>& values,
            int& components) {
    const int index = attribute(p, name);
    size_t count = 0;
    std::string why;
    if (!readFloatAccessor(model, index, allowed, values, count, components, why))
      return fail(where + "/attributes/" + name + ": " + why);
    if (count != vertexCount)
      return fail(accessorPointer(index) + ": " + name + " has " + std::to_string(count) +
                  " elements where POSITION has " + std::to_string(vertexCount));
    return true;
  }

  bool primitive(int meshIndex, int primIndex, const tinygltf::Primitive& p,
                 const std::string& meshName, GltfMesh& mesh) {
    const std::string where =
        "/meshes/" + std::to_string(meshIndex) + "/primitives/" + std::to_string(primIndex);
    const std::string named = "mesh " + quotedText(meshName) + " primitive " +
                              std::to_string(primIndex) + " (" + where + ")";
    if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        p.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      warn(named + ": mode " + modeName(p.mode) + " skipped (only triangles are drawn)");
      return true;
    }
    if (attribute(p, "POSITION") < 0) {
      warn(named + ": no POSITION attribute, skipped");
      return true;
    }
    if (p.material >= 0 && size_t(p.material) >= out.materials.size())
      return fail(where + ": material " + std::to_string(p.material) + " does not exist");

    std::vector<float> positions;
    size_t vertexCount = 0;
    int components = 0;
    std::string why;
    const int positionAccessor = attribute(p, "POSITION");
    if (!readFloatAccessor(model, positionAccessor, {3}, positions, vertexCount, components, why))
      return fail(where + "/attributes/POSITION: " + why);
    // Vertices are copied per primitive, so primitives sharing one accessor each cost its
    // count: the sum is bounded by what a file at the size limit holds as float positions.
    totalVertices += vertexCount;
    const int64_t limit = inputLimits().gltfFileBytes;
    if (totalVertices > size_t(limit) / 12) {
      error = withErrorId(ErrorId::InputLimit,
                          file + ": " + where + ": the primitives have " +
                              std::to_string(totalVertices) +
                              " vertices in all, more than a glTF file may hold, " +
                              overLimit(&InputLimits::gltfFileBytes));
      return false;
    }
    for (size_t i = 0; i < positions.size(); ++i)
      if (!std::isfinite(positions[i]))
        return fail(accessorPointer(positionAccessor) + ": POSITION element " +
                    std::to_string(i / 3) + " is not finite (" + std::to_string(positions[i]) +
                    ")");

    GltfPrimitive prim;
    MeshShape& shape = prim.shape;
    shape.name = meshName + "#" + std::to_string(primIndex);
    shape.materialIndex = p.material;
    shape.vertices.resize(vertexCount);
    for (size_t v = 0; v < vertexCount; ++v) {
      shape.vertices[v].position = {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]};
      shape.bounds.expand(shape.vertices[v].position);
    }
    positions = {};

    std::vector<uint32_t> indices;
    if (p.indices >= 0) {
      if (!readIndexAccessor(model, p.indices, indices, why))
        return fail(where + "/indices: " + why);
      for (size_t i = 0; i < indices.size(); ++i)
        if (indices[i] >= vertexCount)
          return fail(where + ": index " + std::to_string(indices[i]) + " (element " +
                      std::to_string(i) + " of " + accessorPointer(p.indices) +
                      ") is out of range of the vertex count " + std::to_string(vertexCount));
    } else {
      indices.resize(vertexCount);
      for (size_t v = 0; v < vertexCount; ++v) indices[v] = uint32_t(v);
    }
    size_t dropped = 0;
    shape.indices = triangleList(indices, p.mode, dropped);
    if (p.mode == TINYGLTF_MODE_TRIANGLES && indices.size() % 3 != 0)
      warn(named + ": " + std::to_string(indices.size()) +
           " indices is not a multiple of 3; the last " + std::to_string(indices.size() % 3) +
           " are ignored");
    if (shape.indices.empty()) {
      warn(named + ": no triangles with three distinct vertices, skipped");
      return true;
    }

    std::vector<float> values;
    if (attribute(p, "NORMAL") >= 0) {
      if (!read(p, where, "NORMAL", {3}, vertexCount, values, components)) return false;
      bool usable = true;
      for (size_t v = 0; v < vertexCount; ++v) {
        const glm::vec3 n{values[3 * v], values[3 * v + 1], values[3 * v + 2]};
        usable = usable && usableNormal(n);
        shape.vertices[v].normal = usable ? glm::normalize(n) : glm::vec3(0, 1, 0);
      }
      if (!usable) {
        warn(named + ": NORMAL has zero-length or non-finite normals; all are generated");
        prim.generatedNormals = true;
      }
    } else {
      prim.generatedNormals = true;
    }
    if (prim.generatedNormals) generateNormals(shape);

    if (attribute(p, "TEXCOORD_0") >= 0) {
      if (!read(p, where, "TEXCOORD_0", {2}, vertexCount, values, components)) return false;
      for (size_t v = 0; v < vertexCount; ++v) shape.vertices[v].uv = {values[2 * v], values[2 * v + 1]};
    }
    if (attribute(p, "TEXCOORD_1") >= 0) {
      if (!read(p, where, "TEXCOORD_1", {2}, vertexCount, values, components)) return false;
      prim.uv1.resize(vertexCount);
      for (size_t v = 0; v < vertexCount; ++v) prim.uv1[v] = {values[2 * v], values[2 * v + 1]};
    }
    if (attribute(p, "COLOR_0") >= 0) {
      if (!read(p, where, "COLOR_0", {4, 3}, vertexCount, values, components)) return false;
      prim.colors.resize(vertexCount);
      for (size_t v = 0; v < vertexCount; ++v) {
        const float* c = values.data() + v * size_t(components);
        prim.colors[v] = {c[0], c[1], c[2], components == 4 ? c[3] : 1.0f};
      }
    }

    const bool normalMapped =
        p.material >= 0 && out.materials[size_t(p.material)].normalTexture.valid();
    bool tangentsRead = false;
    if (attribute(p, "TANGENT") >= 0 && !prim.generatedNormals) {
      // A file's tangents belong to its normals; with generated normals they are made anew.
      if (!read(p, where, "TANGENT", {4}, vertexCount, values, components)) return false;
      tangentsRead = true;
      for (size_t v = 0; v < vertexCount && tangentsRead; ++v) {
        const glm::vec4 t{values[4 * v], values[4 * v + 1], values[4 * v + 2], values[4 * v + 3]};
        tangentsRead = usableNormal(glm::vec3(t)) && std::isfinite(t.w);
        shape.vertices[v].tangent = {glm::normalize(glm::vec3(t)), t.w < 0.0f ? -1.0f : 1.0f};
      }
      if (!tangentsRead) warn(named + ": TANGENT has unusable tangents; they are generated");
    }
    // Tangents the file gave but that could not be used are replaced, never left half read.
    if (!tangentsRead &&
        (normalMapped || options.tangentsForAll || attribute(p, "TANGENT") >= 0)) {
      generateTangents(shape);
      prim.generatedTangents = true;
    }
    mesh.primitives.push_back(std::move(prim));
    return true;
  }
};

}  // namespace

bool convertMeshes(const tinygltf::Model& model, const std::string& file,
                   const GltfLoadOptions& options, GltfModel& out, std::string& error) {
  PrimitiveReader reader{model, file, options, out, error};
  out.meshes.resize(model.meshes.size());
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    const tinygltf::Mesh& mesh = model.meshes[m];
    GltfMesh& dst = out.meshes[m];
    dst.name = mesh.name.empty() ? "mesh" + std::to_string(m) : mesh.name;
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      if (!reader.primitive(int(m), int(p), mesh.primitives[p], dst.name, dst)) return false;
      if (!mesh.primitives[p].targets.empty())
        reader.warn("mesh " + quotedText(dst.name) + " primitive " + std::to_string(p) +
                    ": morph targets are not read (the base shape is drawn)");
    }
  }
  return true;
}

}  // namespace td::gltf
