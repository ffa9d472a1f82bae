// The ray-traced AO reference (Embree) and how far AO pictures are from it.
//   build/native/bin/teardrop-ao-reference (--model FILE.obj|FILE.tdmesh | --scene NAME)
//       --camera ex,ey,ez,tx,ty,tz [--fov DEGREES] [--size WxH] [--radius R] [--rays N]
//       [--out REFERENCE.png] [--compare LABEL=AO.png]... [--json FILE]
// The camera is the one `teardrop render --camera` makes (vertical field of view 45 degrees
// unless --fov, clip planes fitted to the scene's bounds); a built-in scene without --camera
// keeps its own. --compare takes AO-only pictures of
// the same view and size (Teardrop's `--vis ao`, a peer's AO output; red channel = AO) and
// prints each one's error against the reference (bench/reference/AoReference.h says which).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "Engine.h"
#include "core/Image.h"
#include "core/Json.h"
#include "reference/AoReference.h"
#include "scene/Camera.h"
#include "scenes/BuiltinScenes.h"

using namespace td;

int main(int argc, char** argv) {
  std::string model, sceneName, out, jsonPath;
  std::vector<std::pair<std::string, std::string>> compares;
  glm::vec3 eye(0.0f), target(0.0f, 0.0f, -1.0f);
  bool haveCamera = false;
  float fov = 45.0f;
  AoReferenceOptions o;
  o.width = 1280;
  o.height = 720;
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    const std::string v = i + 1 < argc ? argv[i + 1] : "";
    if (f == "--model") model = v, ++i;
    else if (f == "--scene") sceneName = v, ++i;
    else if (f == "--camera") {
      haveCamera = std::sscanf(v.c_str(), "%f,%f,%f,%f,%f,%f", &eye.x, &eye.y, &eye.z, &target.x, &target.y,
                               &target.z) == 6;
      ++i;
    } else if (f == "--fov") fov = std::stof(v), ++i;
    else if (f == "--size") std::sscanf(v.c_str(), "%dx%d", &o.width, &o.height), ++i;
    else if (f == "--radius") o.radius = std::stof(v), ++i;
    else if (f == "--rays") o.rays = std::stoi(v), ++i;
    else if (f == "--out") out = v, ++i;
    else if (f == "--json") jsonPath = v, ++i;
    else if (f == "--compare") {
      const size_t eq = v.find('=');
      compares.push_back(eq == std::string::npos ? std::make_pair(v, v) : std::make_pair(v.substr(0, eq), v.substr(eq + 1)));
      ++i;
    } else {
      std::fprintf(stderr, "unknown option %s (see the comment at the top of bench/ao_reference.cpp)\n", f.c_str());
      return 2;
    }
  }
  if (model.empty() == sceneName.empty() || (!model.empty() && !haveCamera)) {
    std::fprintf(stderr, "usage: teardrop-ao-reference (--model FILE | --scene NAME) --camera ex,ey,ez,tx,ty,tz "
                         "[--fov D] [--size WxH] [--radius R] [--rays N] [--out F.png] [--compare LABEL=F.png]... [--json F]\n");
    return 2;
  }
  Scene scene;
  std::string error;
  const bool built = model.empty() ? buildBuiltinScene(sceneName, scene, error) : buildModelScene(model, scene, error);
  if (!built) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  // A built-in scene keeps its own camera unless --camera is given.
  if (haveCamera) {
    placeCamera(scene, eye, target);
    fitClipPlanes(scene, sceneBounds(scene));
  }
  Camera* camera = scene.currentCamera();
  if (!camera) {
    std::fprintf(stderr, "the scene has no camera\n");
    return 1;
  }
  if (haveCamera) camera->setFieldOfView(fov);
  camera->setAspectFromSize(o.width, o.height);
  o.viewProjection = camera->projectionMatrix() * camera->viewMatrix();
  const TriangleSoup soup = soupFromScene(scene);
  AoReferenceImage ref;
  if (!traceAmbientOcclusion(soup, o, ref, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  std::printf("reference: %zu triangles, %dx%d, %d rays a pixel, radius %g: %.0f ms\n", soup.indices.size() / 3,
              o.width, o.height, o.rays, double(o.radius), ref.milliseconds);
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
  j.beginObject().field("width", o.width).field("height", o.height).field("rays", o.rays);
  j.field("radius", double(o.radius)).field("triangles", int64_t(soup.indices.size() / 3));
  j.field("reference_ms", ref.milliseconds).key("compared").beginArray();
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
    const AoError e = compareAo(ref, img.pixels, img.width, img.height);
    std::printf("%-28s mean |AO - ref| %.4f  p95 %.4f  | fitted %.3f + %.3f AO: mean %.4f  correlation %.3f\n",
                label.c_str(), e.meanAbs, e.p95Abs, e.fitA, e.fitB, e.fittedMeanAbs, e.correlation);
    j.beginObject().field("label", label).field("file", path).field("mean_abs", e.meanAbs).field("p95_abs", e.p95Abs);
    j.field("fit_a", e.fitA).field("fit_b", e.fitB).field("fitted_mean_abs", e.fittedMeanAbs);
    j.field("correlation", e.correlation).field("pixels", int64_t(e.pixels)).endObject();
  }
  j.endArray().endObject();
  if (!jsonPath.empty() && !writeFileAtomic(jsonPath, j.str() + "\n", error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  return 0;
}
