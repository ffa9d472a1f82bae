#include "ObjLoader.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <unordered_map>

#include "Tangents.h"

namespace td {

namespace {

// tinyobjloader phrases line numbers in several ways ("line 12", "line: 12", "(line 12.)");
// lift the first one to the front so every message reads FILE:LINE: cause.
std::string withLocation(const std::string& path, std::string message) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  std::smatch m;
  static const std::regex lineRe(R"(line:?\s*(\d+))");
  if (std::regex_search(message, m, lineRe)) return path + ":" + m[1].str() + ": " + message;
  return path + ": " + message;
}

// Finds the first face line whose indices are out of range or zero. Only runs on the error
// path, so the parse itself stays a single pass.
std::string locateBadFace(const std::string& path, size_t nv, size_t nvt, size_t nvn) {
  std::ifstream in(path);
  std::string line;
  size_t lineNo = 0, seenV = 0, seenVt = 0, seenVn = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v")
      ++seenV;
    else if (tag == "vt")
      ++seenVt;
    else if (tag == "vn")
      ++seenVn;
    if (tag != "f") continue;
    std::string corner;
    while (ls >> corner) {
      const size_t totals[3] = {nv, nvt, nvn}, seen[3] = {seenV, seenVt, seenVn};
      const char* names[3] = {"vertex", "texcoord", "normal"};
      std::istringstream cs(corner);
      std::string part;
      for (int k = 0; k < 3 && std::getline(cs, part, '/'); ++k) {
        if (part.empty()) continue;
        const long idx = std::strtol(part.c_str(), nullptr, 10);
        // Negative indices count back from the last element read so far.
        const long resolved = idx < 0 ? long(seen[k]) + idx + 1 : idx;
        if (idx == 0 || resolved < 1 || resolved > long(totals[k])) {
          return path + ":" + std::to_string(lineNo) + ": face " + names[k] + " index " + part +
                 " is out of range (the file has " + std::to_string(totals[k]) + " " + names[k] +
                 (totals[k] == 1 ? "" : "s") + ")";
        }
      }
    }
  }
  return path + ": face index out of range";
}

struct CornerKey {
  int v, vt, vn;
  bool operator==(const CornerKey& o) const { return v == o.v && vt == o.vt && vn == o.vn; }
};
struct CornerHash {
  size_t operator()(const CornerKey& k) const {
    return (size_t(uint32_t(k.v)) * 73856093u) ^ (size_t(uint32_t(k.vt)) * 19349663u) ^
           (size_t(uint32_t(k.vn)) * 83492791u);
  }
};

bool finiteVec(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

bool loadObj(const std::string& path, MeshData& out, std::string& error, ObjLoadReport* report,
             std::vector<ObjMaterial>* materials) {
  const auto start = std::chrono::steady_clock::now();
  {
    std::ifstream probe(path);
    if (!probe) {
      error = path + ": cannot open: " + std::strerror(errno);
      return false;
    }
  }
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // fan-triangulated below, so face order maps to file lines
  config.vertex_color = false;
  const auto slash = path.find_last_of('/');
  config.mtl_search_path = slash == std::string::npos ? "./" : path.substr(0, slash + 1);
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config)) {
    error = withLocation(path, reader.Error().empty() ? "parse failed" : reader.Error());
    return false;
  }
  const auto& attrib = reader.GetAttrib();
  const size_t nv = attrib.vertices.size() / 3, nvt = attrib.texcoords.size() / 2,
               nvn = attrib.normals.size() / 3;

  MeshData mesh;
  ObjLoadReport rep;
  rep.positions = nv;
  rep.warnings = reader.Warning();
  const auto& mtls = reader.GetMaterials();
  for (const auto& shape : reader.GetShapes()) {
    const auto& m = shape.mesh;
    // One MeshShape per material used in this OBJ shape, in order of first use.
    std::vector<int> materialOrder;
    for (int id : m.material_ids)
      if (std::find(materialOrder.begin(), materialOrder.end(), id) == materialOrder.end())
        materialOrder.push_back(id);
    if (materialOrder.empty()) materialOrder.push_back(-1);
    for (int materialId : materialOrder) {
      MeshShape s;
      s.name = shape.name;
      if (materialOrder.size() > 1 && materialId >= 0 && size_t(materialId) < mtls.size())
        s.name += "/" + mtls[size_t(materialId)].name;
      std::unordered_map<CornerKey, uint32_t, CornerHash> unique;
      std::vector<bool> needsNormal;
      size_t offset = 0;
      for (size_t f = 0; f < m.num_face_vertices.size(); ++f) {
        const size_t corners = m.num_face_vertices[f];
        const int faceMaterial = f < m.material_ids.size() ? m.material_ids[f] : -1;
        if (faceMaterial != materialId && !(materialOrder.size() == 1)) {
          offset += corners;
          continue;
        }
        if (corners < 3) {
          ++rep.droppedFaces;
          offset += corners;
          continue;
        }
        std::vector<uint32_t> ids;
        ids.reserve(corners);
        for (size_t c = 0; c < corners; ++c) {
          const auto& idx = m.indices[offset + c];
          if (idx.vertex_index < 0 || size_t(idx.vertex_index) >= nv ||
              (idx.texcoord_index >= 0 && size_t(idx.texcoord_index) >= nvt) ||
              (idx.normal_index >= 0 && size_t(idx.normal_index) >= nvn) ||
              idx.texcoord_index < -1 || idx.normal_index < -1) {
            error = locateBadFace(path, nv, nvt, nvn);
            return false;
          }
          const CornerKey key{idx.vertex_index, idx.texcoord_index, idx.normal_index};
          auto [it, inserted] = unique.try_emplace(key, uint32_t(s.vertices.size()));
          if (inserted) {
            Vertex v;
            v.position = {attrib.vertices[3 * key.v], attrib.vertices[3 * key.v + 1],
                          attrib.vertices[3 * key.v + 2]};
            if (key.vt >= 0)
              v.uv = {attrib.texcoords[2 * key.vt], attrib.texcoords[2 * key.vt + 1]};
            bool computed = true;
            if (key.vn >= 0) {
              v.normal = {attrib.normals[3 * key.vn], attrib.normals[3 * key.vn + 1],
                          attrib.normals[3 * key.vn + 2]};
              const float len = glm::length(v.normal);
              computed = !(len > 1e-20f) || !std::isfinite(len);  // zero/NaN: replaced below
              if (!computed) v.normal /= len;
            }
            if (computed) v.normal = glm::vec3(0.0f);
            s.vertices.push_back(v);
            needsNormal.push_back(computed);
          }
          ids.push_back(it->second);
        }
        offset += corners;
        for (size_t c = 1; c + 1 < corners; ++c) {
          const glm::vec3 &a = s.vertices[ids[0]].position, &b = s.vertices[ids[c]].position,
                          &d = s.vertices[ids[c + 1]].position;
          const glm::vec3 n = glm::cross(b - a, d - a);  // |n| = twice the area: area weighting
          const float area2 = glm::length(n);
          if (!(area2 > 0.0f) || !std::isfinite(area2) || !finiteVec(a) || !finiteVec(b) ||
              !finiteVec(d)) {
            ++rep.droppedFaces;
            continue;
          }
          for (uint32_t id : {ids[0], ids[c], ids[c + 1]})
            if (needsNormal[id]) s.vertices[id].normal += n;
          s.indices.insert(s.indices.end(), {ids[0], ids[c], ids[c + 1]});
        }
      }
      for (size_t i = 0; i < s.vertices.size(); ++i) {
        if (!needsNormal[i]) continue;
        ++rep.generatedNormals;
        const float len = glm::length(s.vertices[i].normal);
        s.vertices[i].normal = len > 0.0f ? s.vertices[i].normal / len : glm::vec3(0, 1, 0);
      }
      for (const auto& v : s.vertices)
        if (finiteVec(v.position)) s.bounds.expand(v.position);
      generateTangents(s);
      s.materialIndex = materialId >= 0 && size_t(materialId) < mtls.size() ? materialId : -1;
      rep.triangles += s.triangleCount();
      rep.vertices += s.vertices.size();
      if (!s.indices.empty()) mesh.shapes.push_back(std::move(s));
    }
  }
  if (materials) {
    materials->clear();
    const std::string dir = config.mtl_search_path;
    for (const auto& t : mtls) {
      ObjMaterial om;
      om.name = t.name;
      om.ambient = {t.ambient[0], t.ambient[1], t.ambient[2]};
      om.diffuse = {t.diffuse[0], t.diffuse[1], t.diffuse[2]};
      om.specular = {t.specular[0], t.specular[1], t.specular[2]};
      om.shininess = t.shininess;
      om.opacity = t.dissolve;
      if (!t.diffuse_texname.empty()) om.diffuseMap = dir + t.diffuse_texname;
      if (!t.bump_texname.empty()) om.bumpMap = dir + t.bump_texname;
      materials->push_back(std::move(om));
    }
  }
  if (mesh.shapes.empty()) {
    error = path + ": no triangles (the file has " + std::to_string(nv) + " vertices and no " +
            "usable faces)";
    return false;
  }
  rep.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  out = std::move(mesh);
  if (report) *report = rep;
  return true;
}

}  // namespace td
