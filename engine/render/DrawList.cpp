#include "DrawList.h"

#include <algorithm>
#include <cmath>

#include "DrawTransforms.h"
#include "FrameLights.h"

namespace td {

std::vector<std::string> lightVariantDefines(int count, bool inFrameOrder, unsigned pointMask,
                                             unsigned specularMask) {
  // Past kLightVariants one general program serves all counts, so a scene with many point
  // lights does not compile a program per count. No lights is the variant with no light loop
  // at all: its compiler may drop the material's lighting uniforms, so a material that leaves
  // one unset is reported when a light first reaches it (validation is per material and
  // program).
  if (count < 0 || count > kLightVariants) return {};
  std::vector<std::string> d{"TD_LIGHT_COUNT=" + std::to_string(count),
                             "TD_LIGHT_POINT_MASK=" + std::to_string(pointMask),
                             "TD_LIGHT_SPECULAR_MASK=" + std::to_string(specularMask)};
  if (inFrameOrder) d.push_back("TD_LIGHTS_IN_ORDER");
  return d;
}

void DrawList::build(const std::vector<DrawSource>& sources, const DrawView& view,
                     ChunkOcclusion* occlusion, FrameStats& stats) {
  objects.clear();
  shapes.clear();
  chunks.clear();
  runs.clear();
  const Frustum frustum(view.viewProjection, view.zeroToOneDepth);
  const glm::vec3 eye = view.eye;
  // Squared distance from the eye to a box (0 inside): the drawing order.
  auto distance2 = [&](const Bounds& b) {
    const glm::vec3 d = glm::max(glm::max(b.min - eye, eye - b.max), glm::vec3(0.0f));
    return glm::dot(d, d);
  };
  const int lightCount = std::clamp(view.lightCount, 0, kMaxLights);
  std::vector<bool> lightUsed(size_t(lightCount), false);
  // First what is visible, per object and shape, with its distance; then the draws, front to
  // back: shapes by their nearest visible chunk, chunks by distance within a shape. Near
  // surfaces fill the depth buffer first, so the fragments they hide fail the depth test
  // before shading (early-z) instead of being shaded and overwritten.
  for (const DrawSource& source : sources) {
    if (!source.packed) continue;
    const PackedMesh& packed = *source.packed;
    Object o;
    o.source = source;
    // Inverse-transpose keeps normals perpendicular under non-uniform scale.
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(source.model)));
    o.drawModel = drawModelMatrix(source.model, packed);  // compact positions' grid joins it
    o.drawNormalMatrix = packed.encoding == VertexEncoding::Compact ? normalMatrix / packed.grid.step : normalMatrix;
    const Bounds worldBounds = transformBounds(packed.bounds(), source.model);
    // Only the lights whose range reaches the object are evaluated for it.
    bool inFrameOrder = true;   // the object's lights are exactly the frame's first ones
    unsigned pointMask = 0;     // bit k: the object's k-th light is a point light
    unsigned specularMask = 0;  // ... has a specular colour
    for (int i = 0; i < lightCount; ++i) {
      const GpuLight& light = view.lights[i];
      if (view.lightRangeCulling && !lightReaches(light, worldBounds)) {
        ++stats.lightObjectPairsCulled;
        continue;
      }
      inFrameOrder = inFrameOrder && o.lights == i;
      if (o.lights < kLightVariants) {
        pointMask |= isPointLight(light) ? 1u << o.lights : 0u;
        specularMask |= hasSpecular(light) ? 1u << o.lights : 0u;
      }
      o.lightIndex[o.lights / 4][o.lights % 4] = i;
      ++o.lights;
      lightUsed[size_t(i)] = true;
    }
    o.lightVariant = lightVariantDefines(o.lights, inFrameOrder, pointMask, specularMask);
    ++stats.objectsDrawn;
    for (size_t sh = 0; sh < packed.shapes.size(); ++sh) {
      if (packed.shapes[sh].indexCount == 0) continue;
      const auto& meshChunks = packed.shapes[sh].chunks;
      const size_t first = chunks.size();
      float nearest = INFINITY;
      for (size_t c = 0; c < meshChunks.size(); ++c) {
        const Bounds box = transformBounds(meshChunks[c].bounds, source.model);
        if (!frustum.mayContain(box)) {
          ++stats.chunksCulled;
          continue;
        }
        ++stats.chunksDrawn;
        Chunk chunk;
        chunk.distance2 = distance2(box);
        chunk.chunk = uint32_t(c);
        chunk.box = box;
        chunks.push_back(chunk);
        nearest = std::min(nearest, chunk.distance2);
      }
      if (chunks.size() > first) {
        Shape s;
        s.object = objects.size();
        s.shape = sh;
        s.distance2 = nearest;
        s.firstChunk = first;
        s.chunkCount = chunks.size() - first;
        shapes.push_back(s);
      }
    }
    objects.push_back(std::move(o));
  }
  for (bool used : lightUsed) stats.lightsSkipped += used ? 0 : 1;
  std::stable_sort(shapes.begin(), shapes.end(), [](const Shape& a, const Shape& b) { return a.distance2 < b.distance2; });

  occlusionActive = occlusion && (view.occlusion == OcclusionMode::On ||
                                  (view.occlusion == OcclusionMode::Auto && int(chunks.size()) >= view.occlusionAutoChunks));
  stats.occlusion.active = occlusionActive;
  const std::string inView = std::to_string(chunks.size()) + " chunks in view";
  if (view.occlusion != OcclusionMode::Auto)
    stats.decide("occlusion", occlusionActive, occlusionActive ? "on (the setting)" : "off (the setting)");
  else
    stats.decide("occlusion", occlusionActive,
                 "auto: " + inView + (occlusionActive ? " >= " : " < ") + std::to_string(view.occlusionAutoChunks));
  if (occlusionActive) hideOccluded(*occlusion, view, stats);

  // Chunks near to far within each shape (the hidden ones stay after the count).
  for (const Shape& s : shapes) {
    auto begin = chunks.begin() + long(s.firstChunk), end = begin + long(s.chunkCount);
    std::stable_sort(begin, end, [](const Chunk& a, const Chunk& b) { return a.distance2 < b.distance2; });
  }
  makeRuns();
}

void DrawList::hideOccluded(ChunkOcclusion& occlusion, const DrawView& view, FrameStats& stats) {
  occlusion.beginFrame(view.eye, view.worldEye, view.farPlane);
  stats.occlusion.restarted = occlusion.restarted();
  stats.occlusion.results = occlusion.resultsRead();
  for (Shape& shape : shapes) {
    const Object& o = objects[shape.object];
    const size_t shapeCount = o.source.packed->shapes.size();
    const size_t chunkCount = o.source.packed->shapes[shape.shape].chunks.size();
    // Drawn chunks first, the hidden ones after the shape's count: drawing stops at the count.
    auto begin = chunks.begin() + long(shape.firstChunk), end = begin + long(shape.chunkCount);
    for (auto it = begin; it != end; ++it) {
      it->occlusion = &occlusion.slot(o.source.serial, shape.shape, shapeCount, it->chunk, chunkCount);
      it->hidden = !occlusion.shouldDraw(*it->occlusion, it->box, view.nearPlane);
      if (it->hidden) occlusion.queueBox(*it->occlusion, it->box);
    }
    const auto firstHidden = std::stable_partition(begin, end, [](const Chunk& c) { return !c.hidden; });
    const auto hidden = int(end - firstHidden);
    shape.chunkCount -= size_t(hidden);
    stats.occlusion.chunksHidden += hidden;
    stats.chunksDrawn -= hidden;
  }
}

void DrawList::makeRuns() {
  // A chunk that follows the previous one in the index buffer joins its draw; a chunk whose
  // occlusion query is due is drawn alone inside it (the samples that pass say whether it is
  // in view).
  for (Shape& s : shapes) {
    s.firstRun = runs.size();
    const auto& meshChunks = objects[s.object].source.packed->shapes[s.shape].chunks;
    Run run;
    auto flush = [&] {
      if (run.indexCount > 0 || run.query) runs.push_back(run);
      run = Run{};
    };
    for (size_t i = s.firstChunk; i < s.firstChunk + s.chunkCount; ++i) {
      const Chunk& chunk = chunks[i];
      const MeshChunk& c = meshChunks[chunk.chunk];
      if (chunk.occlusion && !chunk.occlusion->pending) {
        flush();
        run = Run{c.firstIndex, c.indexCount, chunk.occlusion};
        flush();
        continue;
      }
      if (run.indexCount > 0 && run.firstIndex + run.indexCount != c.firstIndex) flush();
      if (run.indexCount == 0) run.firstIndex = c.firstIndex;
      run.indexCount += c.indexCount;
    }
    flush();
    s.runCount = runs.size() - s.firstRun;
  }
}

}  // namespace td
