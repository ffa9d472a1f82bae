#include "AoReference.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "EmbreeScene.h"

#include "assets/PackedMesh.h"
#include "render/Drawables.h"
#include "scene/MeshRenderer.h"
#include "scene/Mesh.h"
#include "scene/Scene.h"

namespace td {

TriangleSoup soupFromScene(Scene& scene) {
  TriangleSoup soup;
  forEachDrawable(scene, [&](GameObject& object, Mesh& mesh, MeshRenderer&) {
    const PackedMesh& packed = *mesh.data();
    const glm::mat4 model = object.transform().worldMatrix();
    for (const PackedShape& s : packed.shapes) {
      const uint32_t base = uint32_t(soup.positions.size());
      for (uint32_t v = 0; v < s.vertexCount; ++v) {
        Vertex vertex;
        readVertex(s.vertices + size_t(v) * s.format.stride, s.format, packed.grid, vertex);
        soup.positions.push_back(glm::vec3(model * glm::vec4(vertex.position, 1.0f)));
      }
      for (uint32_t i = 0; i < s.indexCount; ++i) soup.indices.push_back(base + s.index(i));
    }
  });
  return soup;
}

namespace {

// A small counter-based generator: the same pixel gets the same rays on every run.
uint32_t hash(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}
float unit(uint32_t& state) {
  state = hash(state + 0x9e3779b9u);
  return float(state >> 8) * (1.0f / 16777216.0f);
}

}  // namespace

bool traceAmbientOcclusion(const TriangleSoup& soup, const AoReferenceOptions& o,
                           AoReferenceImage& out, std::string& error) {
  const auto start = std::chrono::steady_clock::now();
  if (o.width <= 0 || o.height <= 0 || o.rays <= 0) return error = "AO reference: empty image or no rays", false;
  EmbreeScene scene;
  if (!scene.build(soup, error)) return false;

  out.width = o.width;
  out.height = o.height;
  out.ao.assign(size_t(o.width) * o.height, 1.0f);
  out.hit.assign(size_t(o.width) * o.height, 0);
  const glm::mat4 inverse = glm::inverse(o.viewProjection);
  // Stratified cosine-weighted directions: an n x m grid of cells, one jittered point each.
  const int rows = std::max(1, int(std::sqrt(double(o.rays)))), cols = (o.rays + rows - 1) / rows;
  forEachRow(o.height, o.threads, [&](int y) {
    for (int x = 0; x < o.width; ++x) {
      glm::vec3 hit, n;
      if (!scene.primaryHit(inverse, x, y, o.width, o.height, hit, n)) continue;
      const glm::vec3 p = hit + n * o.offset;
      const glm::vec3 helper = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
      const glm::vec3 t = glm::normalize(glm::cross(helper, n)), bt = glm::cross(n, t);
      uint32_t state = hash(uint32_t(y) * 0x10000u + uint32_t(x));
      int occluded = 0, cast = 0;
      for (int i = 0; i < rows && cast < o.rays; ++i)
        for (int j = 0; j < cols && cast < o.rays; ++j, ++cast) {
          // Malley: a uniform point on the disc, lifted to the hemisphere (cosine density).
          const float u = (float(i) + unit(state)) / float(rows), w = (float(j) + unit(state)) / float(cols);
          const float r = std::sqrt(u), phi = 6.2831853f * w;
          const float dx = r * std::cos(phi), dy = r * std::sin(phi), dz = std::sqrt(std::max(0.0f, 1.0f - u));
          const glm::vec3 d = t * dx + bt * dy + n * dz;
          occluded += scene.occluded(p, d, o.radius);
        }
      const size_t k = size_t(y) * o.width + x;
      out.ao[k] = 1.0f - float(occluded) / float(cast);
      out.hit[k] = 1;
    }
  });
  out.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return true;
}

namespace {

// Mean SSIM over 7x7 windows (Wang et al. 2004; constants for values in [0, 1]).
double structuralSimilarity(const std::vector<float>& a, const std::vector<float>& b, int w, int h) {
  const int r = 3;
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  double sum = 0;
  long windows = 0;
  for (int y = r; y + r < h; y += 2)
    for (int x = r; x + r < w; x += 2) {
      double ma = 0, mb = 0, aa = 0, bb = 0, ab = 0;
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const size_t k = size_t(y + dy) * w + (x + dx);
          ma += a[k], mb += b[k], aa += double(a[k]) * a[k], bb += double(b[k]) * b[k], ab += double(a[k]) * b[k];
        }
      const double n = (2 * r + 1) * (2 * r + 1);
      ma /= n, mb /= n;
      const double va = aa / n - ma * ma, vb = bb / n - mb * mb, cov = ab / n - ma * mb;
      sum += (2 * ma * mb + c1) * (2 * cov + c2) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
      ++windows;
    }
  return windows ? sum / double(windows) : 1.0;
}

}  // namespace

AoError compareAo(const AoReferenceImage& ref, const std::vector<uint8_t>& rgba, int width, int height) {
  if (width != ref.width || height != ref.height || rgba.size() < size_t(width) * height * 4) return {};
  std::vector<float> ao(size_t(width) * height);
  for (size_t k = 0; k < ao.size(); ++k) ao[k] = float(rgba[4 * k]) / 255.0f;
  return compareAoValues(ref, ao);
}

AoError compareAoValues(const AoReferenceImage& ref, const std::vector<float>& ao) {
  AoError e;
  if (ao.size() != ref.ao.size()) return e;
  std::vector<double> a, r, diffs;
  for (size_t k = 0; k < ref.ao.size(); ++k) {
    if (!ref.hit[k]) continue;
    a.push_back(ao[k]);
    r.push_back(ref.ao[k]);
  }
  e.pixels = a.size();
  if (a.empty()) return e;
  const double n = double(a.size());
  double sa = 0, sr = 0, saa = 0, sar = 0, srr = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    diffs.push_back(std::abs(a[i] - r[i]));
    e.meanAbs += diffs.back() / n;
    sa += a[i], sr += r[i], saa += a[i] * a[i], sar += a[i] * r[i], srr += r[i] * r[i];
  }
  std::sort(diffs.begin(), diffs.end());
  e.p95Abs = diffs[size_t(0.95 * double(diffs.size() - 1))];
  const double va = saa - sa * sa / n, vr = srr - sr * sr / n, cov = sar - sa * sr / n;
  e.fitB = va > 0 ? cov / va : 0.0;
  e.fitA = (sr - e.fitB * sa) / n;
  e.correlation = va > 0 && vr > 0 ? cov / std::sqrt(va * vr) : 0.0;
  for (size_t i = 0; i < a.size(); ++i) e.fittedMeanAbs += std::abs(e.fitA + e.fitB * a[i] - r[i]) / n;
  e.ssim = structuralSimilarity(ao, ref.ao, ref.width, ref.height);
  return e;
}

}  // namespace td
