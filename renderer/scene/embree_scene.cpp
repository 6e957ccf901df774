#include "scene/embree_scene.h"

#include <xmmintrin.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace orator::render {
std::string embreeDeviceConfig() {
  const char* isa = std::getenv("ORATOR_EMBREE_ISA");
  return std::string("isa=") + (isa && *isa ? isa : "avx2");
}

EmbreeScene::EmbreeScene(bool dynamic) : dynamic_(dynamic) {
  device_ = rtcNewDevice(embreeDeviceConfig().c_str());
  if (!device_) throw std::runtime_error("Embree: cannot create a device with '" + embreeDeviceConfig() + "'");
  // Shadow-free covers (corneas) rely on ray masks, which some Embree builds leave out; a
  // node without them would render different pixels, so refuse rather than differ.
  if (!rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_RAY_MASK_SUPPORTED)) {
    rtcReleaseDevice(device_);
    throw std::runtime_error("Embree: this Embree build has no ray-mask support (EMBREE_RAY_MASK), which Orator needs");
  }
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, dynamic ? RTC_SCENE_FLAG_DYNAMIC : RTC_SCENE_FLAG_NONE);
  rtcSetSceneBuildQuality(scene_, dynamic ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_MEDIUM);
}

EmbreeScene::~EmbreeScene() {
  rtcReleaseScene(scene_);
  for (RTCScene part : part_scenes_) rtcReleaseScene(part);
  rtcReleaseDevice(device_);
}

void EmbreeScene::check(const char* what) const {
  const RTCError error = rtcGetDeviceError(device_);
  if (error != RTC_ERROR_NONE) throw std::runtime_error(std::string("Embree: ") + what + " failed (error " + std::to_string(int(error)) + ")");
}

void EmbreeScene::writeVertices(RTCGeometry geometry, const TriangleMesh& mesh, int time_steps) {
  for (int step = 0; step < time_steps; ++step) {
    const std::vector<Vec3>& source =
        (step == 1 && !mesh.positions_close.empty()) ? mesh.positions_close : mesh.positions;
    auto* vertices = static_cast<float*>(rtcGetGeometryBufferData(geometry, RTC_BUFFER_TYPE_VERTEX, unsigned(step)));
    for (size_t i = 0; i < source.size(); ++i)
      for (int k = 0; k < 3; ++k) vertices[3 * i + k] = source[i][k];
  }
}

RTCGeometry EmbreeScene::newTriangleGeometry(const TriangleMesh& mesh, int time_steps) {
  RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryTimeStepCount(geometry, unsigned(time_steps));
  if (mesh.deforming) rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_REFIT);
  for (int step = 0; step < time_steps; ++step)
    rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, unsigned(step), RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                            mesh.positions.size());
  writeVertices(geometry, mesh, time_steps);
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), mesh.indices.size() / 3));
  std::copy(mesh.indices.begin(), mesh.indices.end(), indices);
  return geometry;  // uncommitted: the caller sets its mask first
}

void EmbreeScene::writeTransforms(RTCGeometry instance, const TriangleMesh& mesh, int time_steps) {
  for (int step = 0; step < time_steps; ++step) {
    const RigidTransform& t = (step == 1 && mesh.transform_close) ? *mesh.transform_close : *mesh.transform;
    const Eigen::Matrix<float, 3, 4> columns = t.affine();  // column-major, as Embree wants
    rtcSetGeometryTransform(instance, unsigned(step), RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, columns.data());
  }
}

unsigned EmbreeScene::addMesh(const TriangleMesh& mesh, int time_steps) {
  RTCGeometry geometry;
  if (mesh.transform) {
    // The part's own BVH never changes; only the instance's transforms do.
    RTCScene part = rtcNewScene(device_);
    RTCGeometry triangles = newTriangleGeometry(mesh, 1);
    rtcCommitGeometry(triangles);
    rtcAttachGeometry(part, triangles);
    rtcReleaseGeometry(triangles);
    rtcCommitScene(part);
    part_scenes_.push_back(part);
    geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(geometry, part);
    rtcSetGeometryTimeStepCount(geometry, unsigned(time_steps));
    writeTransforms(geometry, mesh, time_steps);
  } else {
    geometry = newTriangleGeometry(mesh, time_steps);
  }
  rtcSetGeometryMask(geometry, mesh.casts_shadows ? kCameraAndBounceRays | kShadowRays : kCameraAndBounceRays);
  rtcCommitGeometry(geometry);
  const unsigned id = rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);
  check("adding a mesh");
  time_steps_.resize(id + 1, 1);
  time_steps_[id] = time_steps;
  return id;
}

void EmbreeScene::updateTransform(unsigned id, const TriangleMesh& mesh) {
  RTCGeometry instance = rtcGetGeometry(scene_, id);
  writeTransforms(instance, mesh, time_steps_[id]);
  rtcCommitGeometry(instance);
}

void EmbreeScene::updateMeshPositions(unsigned id, const TriangleMesh& mesh) {
  RTCGeometry geometry = rtcGetGeometry(scene_, id);
  writeVertices(geometry, mesh, time_steps_[id]);
  for (int step = 0; step < time_steps_[id]; ++step)
    rtcUpdateGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, unsigned(step));
  rtcCommitGeometry(geometry);
}

unsigned EmbreeScene::addRectLight(const RectLight& light) {
  TriangleMesh quad;
  const Vec3& c = light.center;
  quad.positions = {c - light.half_u - light.half_v, c + light.half_u - light.half_v, c + light.half_u + light.half_v,
                    c - light.half_u + light.half_v};
  quad.indices = {0, 1, 2, 0, 2, 3};
  return addMesh(quad, 1);
}

unsigned EmbreeScene::addSphereLight(const SphereLight& light) {
  RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* point = static_cast<float*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
  point[0] = light.center.x();
  point[1] = light.center.y();
  point[2] = light.center.z();
  point[3] = light.radius_cm;
  rtcCommitGeometry(geometry);
  const unsigned id = rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);
  check("adding a sphere light");
  time_steps_.resize(id + 1, 1);
  return id;
}

void EmbreeScene::commit() {
  rtcCommitScene(scene_);
  check("building the BVH");
}

void EmbreeScene::intersect8(const Ray* rays, int count, float t_far, SurfaceHit* hits, bool* found) const {
  alignas(32) int valid[8];
  alignas(32) RTCRayHit8 rh;
  if (ray_log_)
    for (int k = 0; k < count; ++k)
      ray_log_->push_back({rays[k].origin, rays[k].direction, t_far, rays[k].time, false});
  // Four rays at a time from the rays' two 16-byte groups to Embree's lanes, by transposition.
  for (int base = 0; base < 8; base += 4) {
    const bool present = base < count;  // the caller's array holds whole groups of four
    __m128 origin[4], direction[4];
    for (int k = 0; k < 4; ++k) {
      origin[k] = present ? _mm_load_ps(&rays[base + k].origin.x()) : _mm_setzero_ps();
      direction[k] = present ? _mm_load_ps(&rays[base + k].direction.x()) : _mm_setzero_ps();
    }
    _MM_TRANSPOSE4_PS(origin[0], origin[1], origin[2], origin[3]);
    _MM_TRANSPOSE4_PS(direction[0], direction[1], direction[2], direction[3]);
    float* const origin_lanes[4] = {rh.ray.org_x, rh.ray.org_y, rh.ray.org_z, rh.ray.tnear};
    float* const direction_lanes[4] = {rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z, rh.ray.time};
    for (int c = 0; c < 4; ++c) {
      _mm_store_ps(origin_lanes[c] + base, origin[c]);
      _mm_store_ps(direction_lanes[c] + base, direction[c]);
    }
  }
  for (int k = 0; k < 8; ++k) {
    valid[k] = k < count ? -1 : 0;
    rh.ray.tfar[k] = t_far;
    rh.ray.mask[k] = ~0u;
    rh.ray.id[k] = 0;
    rh.ray.flags[k] = 0;
    rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  // A pixel's camera rays are coherent: Embree's coherent packet traversal then serves the
  // whole packet node by node (it made frames about 10 % faster than the incoherent default,
  // with the same hits; measured 2026-12-17).
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect8(valid, scene_, &context, &rh);
  for (int k = 0; k < count; ++k) {
    found[k] = rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
    if (found[k])
      hits[k] = surfaceHit(rh.ray.tfar[k], Vec3(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]), rh.hit.geomID[k],
                           rh.hit.instID[0][k], rh.hit.primID[k], rh.hit.u[k], rh.hit.v[k]);
  }
}

}  // namespace orator::render
