#include <cstdio>

#include "ObjLoader.h"
#include "core/Json.h"

namespace td {

std::string ObjLoadReport::toJson() const {
  JsonWriter j;
  j.beginObject().field("file", file).field("source", source).field("bytes", bytes);
  j.field("total_ms", milliseconds);
  j.key("stages_ms").beginObject().field("read", readMs).field("parse", parseMs);
  j.field("normals", buildMs).field("chunks", chunkMs).field("pack", packMs);
  j.field("cache", cacheMs).endObject();
  j.field("positions", uint64_t(positions)).field("texcoords", uint64_t(texcoords));
  j.field("normals_in_file", uint64_t(normals)).field("faces", uint64_t(faces));
  j.field("vertices", uint64_t(vertices)).field("triangles", uint64_t(triangles));
  j.field("shapes", uint64_t(shapes)).field("chunks", uint64_t(chunks));
  j.field("materials", uint64_t(materials));
  j.field("dropped", uint64_t(dropped())).field("dropped_faces", uint64_t(droppedFaces));
  j.field("degenerate_triangles", uint64_t(degenerateTriangles));
  j.field("repaired", uint64_t(repaired())).field("generated_normals", uint64_t(generatedNormals));
  j.field("repaired_normals", uint64_t(repairedNormals));
  j.field("bad_attribute_indices", uint64_t(badAttributeIndices));
  j.field("non_finite_positions", uint64_t(nonFinitePositions));
  j.field("encoding", encoding).field("gpu_bytes", gpuBytes);
  j.key("warnings").beginArray();
  size_t from = 0;
  while (from < warnings.size()) {
    size_t nl = warnings.find('\n', from);
    if (nl == std::string::npos) nl = warnings.size();
    if (nl > from) j.value(std::string_view(warnings).substr(from, nl - from));
    from = nl + 1;
  }
  j.endArray().endObject();
  return j.str();
}

std::string ObjLoadReport::summary() const {
  char line[512];
  std::snprintf(line, sizeof line,
                "%s (%s, %.1f MB): %zu vertices, %zu triangles, %zu shapes, %zu chunks in %.0f ms "
                "(read %.0f, parse %.0f, normals %.0f, chunks %.0f, pack %.0f, cache %.0f); "
                "dropped %zu, repaired %zu, generated normals %zu",
                file.c_str(), source.c_str(), double(bytes) / 1e6, vertices, triangles, shapes,
                chunks, milliseconds, readMs, parseMs, buildMs, chunkMs, packMs, cacheMs,
                dropped(), repaired(), generatedNormals);
  return line;
}

}  // namespace td
