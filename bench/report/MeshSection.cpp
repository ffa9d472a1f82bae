// mesh: the mesh cache's vertex encodings (engine/assets/PackedMesh.h, docs/mesh-cache.md):
// exact float32 vertices against compact ones (uint16 positions on the mesh's power-of-two
// grid, snorm8 normals, unorm16 uvs), on the generated city at scale 0.1.
// Error: every vertex of the compact cache as the renderer decodes it (readVertex), against
// the same vertex of the exact cache (the OBJ's values in float32, the reference), in double
// precision; and the two encodings' forward pictures from the street camera, 8-bit.
// Cost: reading the cache (readMeshCache: map, validate, checksum; warm page cache), both
// encodings interleaved run by run; the forward frame, the file and the GPU bytes are kept as
// parameters.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ReportRender.h"
#include "ReportWorkloads.h"
#include "assets/MeshCache.h"
#include "assets/ObjLoader.h"
#include "core/Clock.h"
#include "builders/BuiltinScenes.h"

namespace fs = std::filesystem;

namespace td::report {
namespace {

constexpr double kCityScale = 0.1;

const VertexEncoding kEncodings[] = {VertexEncoding::Exact, VertexEncoding::Compact};

// The cache of the city in `encoding`, beside its OBJ (so its atlas path stays relative):
// written from the OBJ when missing, older than the OBJ, or unreadable (another version).
bool cacheFor(const CityFiles& city, VertexEncoding encoding, std::string& path, std::string& error) {
  path = city.dir + "/city." + encodingName(encoding) + ".tdmesh";
  std::error_code ec;
  if (fs::exists(path, ec) && fs::last_write_time(path, ec) >= fs::last_write_time(city.obj, ec)) {
    PackedMesh probe;
    std::string stale;
    if (readMeshCache(path, probe, stale) && probe.encoding == encoding) return true;
  }
  ObjLoadOptions options;
  options.encoding = encoding;
  PackedMesh mesh;
  ObjLoadReport report;
  return loadObjPacked(city.obj, options, mesh, error, &report) && writeMeshCache(path, mesh, report, error);
}

struct VertexError {
  double position = 0, normalDegrees = 0, uv = 0, uvLength = 0;
};

// Vertex by vertex (both caches come from one parse order of the same OBJ).
bool vertexError(const PackedMesh& reference, const PackedMesh& other, VertexError& e, std::string& error) {
  if (reference.shapes.size() != other.shapes.size()) return error = "the encodings have different shapes", false;
  for (size_t s = 0; s < reference.shapes.size(); ++s) {
    const PackedShape &a = reference.shapes[s], &b = other.shapes[s];
    if (a.vertexCount != b.vertexCount) return error = "shape " + a.name + ": different vertex counts", false;
    for (uint32_t i = 0; i < a.vertexCount; ++i) {
      Vertex va, vb;
      readVertex(a.vertices + size_t(i) * a.format.stride, a.format, reference.grid, va);
      readVertex(b.vertices + size_t(i) * b.format.stride, b.format, other.grid, vb);
      e.position = std::max(e.position, glm::length(glm::dvec3(va.position) - glm::dvec3(vb.position)));
      const glm::dvec3 na(va.normal), nb(vb.normal);
      if (glm::length(na) > 0 && glm::length(nb) > 0) {
        // atan2 of |cross| and dot: exact for small angles, where acos(dot) is not.
        const double deg = std::atan2(glm::length(glm::cross(na, nb)), glm::dot(na, nb)) * 180.0 / M_PI;
        e.normalDegrees = std::max(e.normalDegrees, deg);
      }
      const glm::dvec2 d = glm::dvec2(va.uv) - glm::dvec2(vb.uv);
      e.uv = std::max({e.uv, std::abs(d.x), std::abs(d.y)});
      e.uvLength = std::max(e.uvLength, glm::length(d));
    }
  }
  return true;
}

// Bytes per vertex: the stride when every shape shares one, else the mean.
double vertexBytes(const PackedMesh& m) {
  double bytes = 0, vertices = 0;
  for (const PackedShape& s : m.shapes) bytes += double(s.vertexCount) * s.format.stride, vertices += s.vertexCount;
  return vertices > 0 ? bytes / vertices : 0.0;
}

int differingChannelsMax(const Image& a, const Image& b, double& differing) {
  int worst = 0;
  long pixels = 0, changed = 0;
  for (size_t i = 0; i + 3 < a.pixels.size() && i + 3 < b.pixels.size(); i += 4) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c])));
    worst = std::max(worst, d);
    changed += d > 0;
    ++pixels;
  }
  differing = pixels ? double(changed) / double(pixels) : 0.0;
  return worst;
}

bool measureMesh(const RunSettings& run, Section& s, std::string& error) {
  CityFiles city;
  if (!cityAtScale(run, kCityScale, city, error)) return false;
  s.title = "Mesh cache vertex encodings";
  s.question = "How far are the compact cache's quantised vertices from the exact ones, and what do they save "
               "in file size, load time and GPU memory?";
  s.workload = "the generated city at scale 0.1 (seed 1): every vertex; frame: forward, street camera "
               "(city.view.json), " +
               std::to_string(run.width) + "x" + std::to_string(run.height);
  s.cost = "reading the cache (readMeshCache: map, validate, checksum; warm page cache), median over "
           "interleaved runs, ms; frame_ms (forward frame, glFinish each frame) is a parameter";
  // Positions are the error that scales with the model: normals (snorm8, < 0.5 degrees) and uvs
  // (unorm16) have fixed bounds, but a position is off by up to half a grid step, a fixed share
  // of the model's largest side, and a moved vertex moves silhouettes and seams.
  s.metric = "position_rel";
  s.metricText = "largest vertex position error as a fraction of the model's largest side";
  // A model framed to fill a 4096-pixel view has its largest side across 4096 pixels: a vertex
  // moved by under 1/8192 of it stays within half a pixel, so no silhouette moves by a pixel.
  s.knee.kind = "absolute";
  s.knee.bound = 1.0 / 8192.0;
  s.defaultLabel = encodingName(ObjLoadOptions{}.encoding);
  s.defaultReason = "the library keeps any model bit-exact unless asked (--compact): compact's error depends "
                    "on the model's extent and lattice; the demo, which ships the city, converts with --compact";
  s.notes.push_back("The library's default is the exact encoding (ObjLoadOptions); `./teardrop demo` converts the "
                    "city with --compact, so the browser page ships the compact point.");

  std::vector<std::string> paths;
  std::vector<std::shared_ptr<const PackedMesh>> meshes;
  for (VertexEncoding e : kEncodings) {
    std::string path;
    if (!cacheFor(city, e, path, error)) return false;
    auto mesh = std::make_shared<PackedMesh>();
    if (!readMeshCache(path, *mesh, error)) return false;  // untimed: warms the page cache
    paths.push_back(path);
    meshes.push_back(std::move(mesh));
  }
  const Bounds bounds = meshes[0]->bounds();
  const glm::vec3 size = bounds.max - bounds.min;
  const double extent = std::max({size.x, size.y, size.z});

  // Load and frame times, interleaved: every encoding once per round.
  std::vector<std::vector<double>> loadMs(paths.size());
  std::vector<std::vector<RenderResult>> frames(paths.size());
  for (int r = 0; r < run.runs; ++r) {
    for (size_t i = 0; i < paths.size(); ++i) {
      PackedMesh loaded;
      const int64_t start = monotonicNs();
      if (!readMeshCache(paths[i], loaded, error)) return false;
      loadMs[i].push_back(double(monotonicNs() - start) * 1e-6);
    }
    for (size_t i = 0; i < paths.size(); ++i) {
      RenderJob job;
      job.options.renderPath = RenderPath::Forward;
      const std::shared_ptr<const PackedMesh> mesh = meshes[i];
      job.build = [&city, mesh](Engine& e, std::string& err) {
        buildMeshScene(mesh, e.scene());
        if (!placeCityView(city, e.scene(), "street")) return err = "no street view", false;
        return true;
      };
      RenderResult res;
      if (!renderJob(run, job, run.frames, res, error)) return false;
      frames[i].push_back(std::move(res));
    }
  }

  for (size_t i = 0; i < paths.size(); ++i) {
    const PackedMesh& m = *meshes[i];
    VertexError e;
    if (!vertexError(*meshes[0], m, e, error)) return false;
    double differing = 0;
    const int worst = differingChannelsMax(frames[0].back().picture, frames[i].back().picture, differing);
    const FrameStats& last = frames[i].back().last;
    std::error_code ec;
    Point p;
    p.label = encodingName(kEncodings[i]);
    p.params = {{"vertex_bytes", vertexBytes(m)},
                {"file_bytes", double(fs::file_size(paths[i], ec))},
                {"gpu_mesh_bytes", double(m.gpuBytes())},
                {"gpu_buffer_bytes", double(last.memory.bufferBytes)},
                {"gpu_bytes", double(last.memory.total())},
                {"frame_ms", frameMs(frames[i])},
                {"grid_step", kEncodings[i] == VertexEncoding::Compact ? double(m.grid.step) : 0.0},
                {"vertices", double(m.vertexCount())}};
    p.textParams = {{"encoding", encodingName(kEncodings[i])}};
    p.error = {{"position_abs", e.position},
               {"position_rel", extent > 0 ? e.position / extent : 0.0},
               {"normal_deg", e.normalDegrees},
               {"uv_max", e.uv},
               {"uv_length_max", e.uvLength},
               {"picture_max_8bit", double(worst)},
               {"picture_differing", differing}};
    p.ms = median(loadMs[i]);
    s.points.push_back(p);
  }
  // What the numbers say about the stated bounds (docs/mesh-cache.md, the tests, the README).
  const PackedMesh& compact = *meshes.back();
  VertexError ce;
  if (!vertexError(*meshes[0], compact, ce, error)) return false;
  char line[400];
  std::snprintf(line, sizeof line,
                "Compact positions: %s on the city (grid step %g); a model of the same extent off its lattice "
                "is off by up to step*sqrt(3)/2 = %.3g, %.3g of its largest side.",
                ce.position == 0 ? "exact" : "not exact", double(compact.grid.step),
                double(compact.grid.step) * std::sqrt(3.0) / 2.0, double(compact.grid.step) * std::sqrt(3.0) / 2.0 / extent);
  s.notes.push_back(line);
  std::snprintf(line, sizeof line,
                "Compact uv: largest error per component %.4g = %.4f x 1/131070 (half a unorm16 step, plus "
                "float32 rounding) = %.4f x 1/65535; compact vertex: %g bytes.",
                ce.uv, ce.uv * 131070.0, ce.uv * 65535.0, vertexBytes(compact));
  s.notes.push_back(line);
  s.notes.push_back("uv_max is per component (docs/mesh-cache.md's bound); uv_length_max is the length of the uv "
                    "difference, what MeshCache.CompactStaysWithinTheStatedBound asserts. vertex_bytes is the "
                    "stored stride (the mean where shapes differ, e.g. float uvs outside [0,1]).");
  // No checks: two encodings are not an ordered parameter.
  return true;
}

const bool registered = registerSection("mesh", measureMesh);

}  // namespace
}  // namespace td::report
