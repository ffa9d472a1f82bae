// The ray-traced AO reference (Embree) and how far AO pictures are from it.
//   build/native/bin/teardrop-ao-reference (--model FILE.obj|FILE.tdmesh | --scene NAME)
//       --camera ex,ey,ez,tx,ty,tz [--fov DEGREES] [--size WxH] [--radius R] [--rays N]
//       [--out REFERENCE.png] [--values REFERENCE.bin] [--compare LABEL=AO.png]...
//       [--compare-values LABEL=AO.f32]... [--json FILE]
//   build/native/bin/teardrop-ao-reference --reference REFERENCE.bin [--compare...]... [--json FILE]
// The camera is the one `teardrop render --camera` makes (vertical field of view 45 degrees
// unless --fov, clip planes fitted to the scene's bounds); a built-in scene without --camera
// keeps its own. --compare takes AO-only pictures of
// the same view and size (Teardrop's `--vis ao`, a peer's AO output; red channel = AO) and
// prints each one's error against the reference (bench/reference/AoReference.h says which).
// --compare-values takes AO as raw floats (one a pixel, row 0 = top) and compares them with
// compareAoValues, as the report's ao section does. --values keeps the traced reference as a
// file and --reference reads one instead of tracing (no model or camera then): the report's
// browser AO (tools/report/web/) traces each camera once (bench/reference/AoValuesFile.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "Engine.h"
#include "core/Image.h"
#include "core/Json.h"
#include "reference/AoReference.h"
#include "reference/AoValuesFile.h"
#include "scene/Camera.h"
#include "builders/BuiltinScenes.h"

using namespace td;

namespace {

// What to trace: a model or a built-in scene, and the camera (none: the scene's own).
struct CameraSpec {
  std::string model, sceneName;
  glm::vec3 eye{0.0f}, target{0.0f, 0.0f, -1.0f};
  bool given = false;
  float fov = 45.0f;
};

bool traceReference(const CameraSpec& c, AoReferenceOptions& o, AoReferenceImage& ref, size_t& triangles,
                    std::string& error) {
  Scene scene;
  const bool built = c.model.empty() ? buildBuiltinScene(c.sceneName, scene, error) : buildModelScene(c.model, scene, error);
  if (!built) return false;
  // A built-in scene keeps its own camera unless --camera is given.
  if (c.given) {
    placeCamera(scene, c.eye, c.target);
    fitClipPlanes(scene, sceneBounds(scene));
  }
  Camera* camera = scene.currentCamera();
  if (!camera) return error = "the scene has no camera", false;
  if (c.given) camera->setFieldOfView(c.fov);
  camera->setAspectFromSize(o.width, o.height);
  o.viewProjection = camera->projectionMatrix() * camera->viewMatrix();
  const TriangleSoup soup = soupFromScene(scene);
  triangles = soup.indices.size() / 3;
  return traceAmbientOcclusion(soup, o, ref, error);
}

}  // namespace

int main(int argc, char** argv) {
  std::string out, jsonPath, valuesOut, referenceIn;
  std::vector<std::pair<std::string, std::string>> compares, compareValues;
  CameraSpec camera;
  AoReferenceOptions o;
  o.width = 1280;
  o.height = 720;
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    const std::string v = i + 1 < argc ? argv[i + 1] : "";
    if (f == "--model") camera.model = v, ++i;
    else if (f == "--scene") camera.sceneName = v, ++i;
    else if (f == "--camera") {
      glm::vec3& e = camera.eye;
      glm::vec3& t = camera.target;
      camera.given = std::sscanf(v.c_str(), "%f,%f,%f,%f,%f,%f", &e.x, &e.y, &e.z, &t.x, &t.y, &t.z) == 6;
      ++i;
    } else if (f == "--fov") camera.fov = std::stof(v), ++i;
    else if (f == "--size") std::sscanf(v.c_str(), "%dx%d", &o.width, &o.height), ++i;
    else if (f == "--radius") o.radius = std::stof(v), ++i;
    else if (f == "--rays") o.rays = std::stoi(v), ++i;
    else if (f == "--out") out = v, ++i;
    else if (f == "--json") jsonPath = v, ++i;
    else if (f == "--values") valuesOut = v, ++i;
    else if (f == "--reference") referenceIn = v, ++i;
    else if (f == "--compare" || f == "--compare-values") {
      const size_t eq = v.find('=');
      (f == "--compare" ? compares : compareValues)
          .push_back(eq == std::string::npos ? std::make_pair(v, v) : std::make_pair(v.substr(0, eq), v.substr(eq + 1)));
      ++i;
    } else {
      std::fprintf(stderr, "unknown option %s (see the comment at the top of bench/ao_reference.cpp)\n", f.c_str());
      return 2;
    }
  }
  const bool traced = referenceIn.empty();
  if (traced && (camera.model.empty() == camera.sceneName.empty() || (!camera.model.empty() && !camera.given))) {
    std::fprintf(stderr, "usage: teardrop-ao-reference (--model FILE | --scene NAME) --camera ex,ey,ez,tx,ty,tz "
                         "[--fov D] [--size WxH] [--radius R] [--rays N] [--out F.png] [--values F.bin] "
                         "[--compare LABEL=F.png]... [--compare-values LABEL=F.f32]... [--json F]\n"
                         "       teardrop-ao-reference --reference F.bin [--compare...]... [--json F]\n");
    return 2;
  }
  std::string error;
  AoReferenceImage ref;
  size_t triangles = 0;
  if (!traced) {
    if (!readAoValues(referenceIn, ref, error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    o.width = ref.width;
    o.height = ref.height;
  } else if (!traceReference(camera, o, ref, triangles, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  } else {
    std::printf("reference: %zu triangles, %dx%d, %d rays a pixel, radius %g: %.0f ms\n", triangles, o.width,
                o.height, o.rays, double(o.radius), ref.milliseconds);
    if (!valuesOut.empty() && !writeAoValues(valuesOut, ref, error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
  }
  if (!out.empty()) {
    Image img;
    img.width = o.width;
    img.height = o.height;
    img.pixels.resize(size_t(o.width) * o.height * 4);
    for (size_t k = 0; k < ref.ao.size(); ++k) {
      const auto g = uint8_t(std::lround(std::clamp(ref.ao[k], 0.0f, 1.0f) * 255.0f));
      img.pixels[4 * k] = img.pixels[4 * k + 1] = img.pixels[4 * k + 2] = g;
      img.pixels[4 * k + 3] = 255;
    }
    if (!writePng(out, img, error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
  }
  JsonWriter j;
  j.beginObject().field("width", o.width).field("height", o.height);
  if (traced) {
    j.field("rays", o.rays).field("radius", double(o.radius)).field("triangles", int64_t(triangles));
    j.field("reference_ms", ref.milliseconds);
  } else {
    j.field("reference", referenceIn);
  }
  j.key("compared").beginArray();
  auto report = [&](const std::string& label, const std::string& path, const AoError& e) {
    std::printf("%-28s mean |AO - ref| %.4f  p95 %.4f  | fitted %.3f + %.3f AO: mean %.4f  correlation %.3f  ssim %.3f\n",
                label.c_str(), e.meanAbs, e.p95Abs, e.fitA, e.fitB, e.fittedMeanAbs, e.correlation, e.ssim);
    j.beginObject().field("label", label).field("file", path).field("mean_abs", e.meanAbs).field("p95_abs", e.p95Abs);
    j.field("fit_a", e.fitA).field("fit_b", e.fitB).field("fitted_mean_abs", e.fittedMeanAbs);
    j.field("correlation", e.correlation).field("ssim", e.ssim).field("pixels", int64_t(e.pixels)).endObject();
  };
  for (const auto& [label, path] : compares) {
    Image img;
    if (!loadImage(path, img, error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    if (img.width != o.width || img.height != o.height) {
      std::fprintf(stderr, "%s: %dx%d, the reference is %dx%d\n", path.c_str(), img.width, img.height, o.width, o.height);
      return 1;
    }
    report(label, path, compareAo(ref, img.pixels, img.width, img.height));
  }
  for (const auto& [label, path] : compareValues) {
    std::vector<float> ao;
    if (!readAoPicture(path, size_t(o.width) * size_t(o.height), ao, error)) {
      std::fprintf(stderr, "%s (the reference is %dx%d)\n", error.c_str(), o.width, o.height);
      return 1;
    }
    report(label, path, compareAoValues(ref, ao));
  }
  j.endArray().endObject();
  if (!jsonPath.empty() && !writeFileAtomic(jsonPath, j.str() + "\n", error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  return 0;
}
