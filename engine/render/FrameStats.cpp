#include "FrameStats.h"

#include <algorithm>

#include "core/Json.h"

namespace td {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string RunStats::toJson() const {
  JsonWriter j;
  const FrameStats& f = lastFrame;
  j.beginObject();
  j.field("api", api).field("path", path).field("scene", scene);
  j.field("width", width).field("height", height).field("frames", frames);
  j.key("passes").beginArray();
  for (const auto& p : f.passes) j.value(p);
  j.endArray();
  j.key("culled_passes").beginArray();
  for (const auto& p : f.culledPasses) j.value(p);
  j.endArray();
  j.key("pass_ms").beginArray();
  for (const auto& t : f.passTimes)
    j.beginObject().field("pass", t.pass).field("ms", t.ms).field("source", t.gpu ? "gpu" : "cpu").endObject();
  j.endArray();
  j.field("draw_calls", f.drawCalls).field("triangles", f.triangles);
  j.field("objects_drawn", f.objectsDrawn);
  j.field("chunks_drawn", f.chunksDrawn).field("chunks_culled", f.chunksCulled);
  j.key("depth").beginObject().field("mode", f.depth.mode).field("format", f.depth.format);
  j.field("reason", f.depth.reason).field("far", f.depth.far).endObject();
  j.key("occlusion").beginObject().field("active", f.occlusion.active);
  j.field("chunks_hidden", f.occlusion.chunksHidden).field("queries", f.occlusion.queries);
  j.field("boxes", f.occlusion.boxes).field("results", f.occlusion.results);
  j.field("restarted", f.occlusion.restarted).endObject();
  j.key("lights").beginObject().field("in_block", f.lights).field("dropped", f.lightsDropped);
  j.field("skipped", f.lightsSkipped).field("object_pairs_culled", f.lightObjectPairsCulled);
  j.field("dark", f.lightsDark).field("out_of_view", f.lightsOutOfView);
  j.endObject();
  j.key("effects").beginObject();
  for (const auto& e : f.effects) j.key(e.name).beginObject().field("ran", e.ran).field("reason", e.reason).endObject();
  j.endObject();
  j.key("uniform_uploads").beginObject().field("frame_block", f.frameBlockUploads);
  j.field("per_draw_calls", f.uniformCalls).endObject();
  j.key("gl_error_checks").beginObject().field("this_frame", f.glErrorChecked);
  j.field("so_far", int64_t(f.glErrorChecks)).endObject();
  j.field("gpu_bytes", f.memory.total());
  j.key("gpu_bytes_by_kind").beginObject();
  j.field("buffers", f.memory.bufferBytes).field("textures", f.memory.textureBytes);
  j.field("render_targets", f.memory.renderTargetBytes).endObject();
  j.key("render_targets").beginArray();
  for (const auto& t : f.renderTargets) {
    j.beginObject().field("name", t.name).field("format", t.format).field("width", t.width);
    j.field("height", t.height).field("bytes", t.bytes).endObject();
  }
  j.endArray();
  j.field("gbuffer_bytes_per_pixel", f.gbufferBytesPerPixel);
  if (f.ssaoSamples > 0)
    j.key("ssao").beginObject().field("estimator", f.ssaoEstimator).field("samples", f.ssaoSamples)
        .field("radius", double(f.ssaoRadius))
        .field("resolution", f.ssaoHalfResolution ? "half" : "full").endObject();
  j.key("shadows").beginObject().field("active", f.shadows.light >= 0);
  if (f.shadows.light >= 0) {
    j.field("light", f.shadows.light).field("cascades", f.shadows.cascades);
    j.field("resolution", f.shadows.resolution).field("filter", f.shadows.filter);
    j.key("splits").beginArray();
    for (float d : f.shadows.splits) j.value(double(d));
    j.endArray();
    j.field("draws", f.shadows.draws).field("triangles", f.shadows.triangles);
  }
  j.endObject();
  if (!visMode.empty()) j.field("vis", visMode);
  j.key("programs").beginArray();
  for (const auto& p : f.programs) j.value(p);
  j.endArray();
  j.key("shader_errors").beginArray();
  for (const auto& e : f.shaderErrors) j.value(e);
  j.endArray();
  j.field("frame_ms", median(frameMs));
  j.key("frame_ms_all").beginArray();
  for (double ms : frameMs) j.value(ms);
  j.endArray();
  if (!capabilitiesJson.empty()) j.key("capabilities").raw(capabilitiesJson);
  if (!extraJson.empty()) j.key("extra").raw(extraJson);
  j.endObject();
  return j.str();
}

}  // namespace td
