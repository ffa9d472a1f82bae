#include "EmbreeScene.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace td {

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

bool EmbreeScene::build(const TriangleSoup& soup, std::string& error) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) return error = "Embree: cannot create a device", false;
  scene_ = rtcNewScene(device_);
  const size_t triangles = soup.indices.size() / 3;
  if (triangles > 0) {
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), soup.positions.size()));
    auto* ix = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(uint32_t), triangles));
    if (!v || !ix) {
      rtcReleaseGeometry(g);
      return error = "Embree: out of memory for " + std::to_string(triangles) + " triangles", false;
    }
    for (size_t i = 0; i < soup.positions.size(); ++i)
      v[3 * i] = soup.positions[i].x, v[3 * i + 1] = soup.positions[i].y, v[3 * i + 2] = soup.positions[i].z;
    std::copy(soup.indices.begin(), soup.indices.begin() + long(3 * triangles), ix);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(scene_);
  if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) return error = "Embree: building the scene failed", false;
  return true;
}

bool EmbreeScene::primaryHit(const glm::mat4& inverse, int x, int y, int width, int height, glm::vec3& point,
                             glm::vec3& normal) const {
  // Pixel centre to a world-space ray (row 0 at the top, NDC y up).
  const glm::vec2 ndc((float(x) + 0.5f) / float(width) * 2.0f - 1.0f,
                      1.0f - (float(y) + 0.5f) / float(height) * 2.0f);
  const glm::vec4 nearPoint = inverse * glm::vec4(ndc, -1.0f, 1.0f);
  const glm::vec4 farPoint = inverse * glm::vec4(ndc, 1.0f, 1.0f);
  const glm::vec3 a = glm::vec3(nearPoint) / nearPoint.w, b = glm::vec3(farPoint) / farPoint.w;
  const glm::vec3 dir = glm::normalize(b - a);
  RTCRayHit rh{};
  rh.ray.org_x = a.x, rh.ray.org_y = a.y, rh.ray.org_z = a.z;
  rh.ray.dir_x = dir.x, rh.ray.dir_y = dir.y, rh.ray.dir_z = dir.z;
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = glm::length(b - a);
  rh.ray.mask = ~0u;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcIntersect1(scene_, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  normal = glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
  if (glm::dot(normal, dir) > 0.0f) normal = -normal;  // the side facing the camera
  point = a + dir * rh.ray.tfar;
  return true;
}

bool EmbreeScene::occluded(const glm::vec3& origin, const glm::vec3& dir, float length) const {
  RTCRay ray{};
  ray.org_x = origin.x, ray.org_y = origin.y, ray.org_z = origin.z;
  ray.dir_x = dir.x, ray.dir_y = dir.y, ray.dir_z = dir.z;
  ray.tnear = 0.0f;
  ray.tfar = length;
  ray.mask = ~0u;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcOccluded1(scene_, &context, &ray);
  return ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

void forEachRow(int height, int threads, const std::function<void(int y)>& row) {
  std::atomic<int> next{0};
  auto work = [&] {
    for (int y; (y = next++) < height;) row(y);
  };
  const int n = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}

}  // namespace td
