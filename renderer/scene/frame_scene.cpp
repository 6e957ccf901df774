#include "scene/frame_scene.h"

#include <chrono>
#include <stdexcept>

namespace orator::render {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Every per-vertex array matches the positions and every index is in range: the BVH buffers and
// the shading code index them blindly.
void checkMeshBuffers(const TriangleMesh& mesh) {
  const size_t n = mesh.positions.size();
  auto sized = [&](const std::vector<Vec3>& v) { return v.empty() || v.size() == n; };
  if (!sized(mesh.positions_close) || !sized(mesh.normals) || !sized(mesh.normals_close) ||
      (!mesh.normals_close.empty() && mesh.normals.empty()))
    throw std::invalid_argument("mesh '" + mesh.name + "' has per-vertex arrays of different lengths");
  if (mesh.indices.size() % 3 != 0) throw std::invalid_argument("mesh '" + mesh.name + "' has a partial triangle");
  for (std::uint32_t i : mesh.indices)
    if (i >= n) throw std::invalid_argument("mesh '" + mesh.name + "' refers to vertex " + std::to_string(i) + " of " + std::to_string(n));
  for (const Vec3& p : mesh.positions)
    if (!p.allFinite()) throw std::invalid_argument("mesh '" + mesh.name + "' has a vertex that is not a finite number");
}

}  // namespace

FrameScene::FrameScene(const SceneDescription& scene, bool motion_blur) : scene_(scene), motion_blur_(motion_blur) {
  meshes_ = scene.meshes;
  const auto subdivision_start = Clock::now();
  for (const SubdivisionSurface& surface : scene.subdivision_surfaces)
    refiners_.push_back(std::make_unique<SubdivisionRefiner>(surface));
  refineSubdivisionSurfaces(scene);
  timings_.subdivision_seconds = secondsSince(subdivision_start);

  for (const TriangleMesh& mesh : meshes_) checkMeshBuffers(mesh);
  for (const TriangleMesh& mesh : meshes_) {
    if (mesh.transform && (mesh.deforming || !mesh.positions_close.empty()))
      throw std::invalid_argument("mesh '" + mesh.name + "' is a rigid part and cannot also deform");
    if (mesh.transform_close && !mesh.transform)
      throw std::invalid_argument("mesh '" + mesh.name + "' has a closing transform but no opening one");
  }
  for (const TriangleMesh& mesh : meshes_)
    if (mesh.material < 0 || size_t(mesh.material) >= scene.materials.size() || !scene.materials[size_t(mesh.material)])
      throw std::invalid_argument("mesh '" + mesh.name + "' refers to material " + std::to_string(mesh.material) +
                                  ", which the scene does not have");

  const auto bvh_start = Clock::now();
  bool dynamic = !refiners_.empty();
  for (const TriangleMesh& mesh : meshes_) dynamic = dynamic || mesh.deforming || mesh.transform;
  bvh_ = std::make_unique<EmbreeScene>(dynamic);
  for (size_t i = 0; i < meshes_.size(); ++i) {
    const TriangleMesh& m = meshes_[i];
    const bool moving = motion_blur_ && (m.deforming || !m.positions_close.empty() || m.transform);
    const unsigned id = bvh_->addMesh(meshes_[i], moving ? 2 : 1);
    mesh_geometry_.push_back(id);
    geometry_.resize(id + 1, {GeometryRef::Kind::Mesh, 0});
    geometry_[id] = {GeometryRef::Kind::Mesh, i};
  }
  for (size_t i = 0; i < scene.rect_lights.size(); ++i) {
    const unsigned id = bvh_->addRectLight(scene.rect_lights[i]);
    geometry_.resize(id + 1, {GeometryRef::Kind::Mesh, 0});
    geometry_[id] = {GeometryRef::Kind::RectLight, i};
  }
  for (size_t i = 0; i < scene.sphere_lights.size(); ++i) {
    const unsigned id = bvh_->addSphereLight(scene.sphere_lights[i]);
    geometry_.resize(id + 1, {GeometryRef::Kind::Mesh, 0});
    geometry_[id] = {GeometryRef::Kind::SphereLight, i};
  }
  bvh_->commit();
  timings_.bvh_seconds = secondsSince(bvh_start);
  lights_ = std::make_unique<LightSampler>(scene);
  // The geometry now lives in meshes_ and the refiners; keep only the rest of the description.
  scene_.meshes.clear();
  scene_.subdivision_surfaces.clear();
}

void FrameScene::refineSubdivisionSurfaces(const SceneDescription& scene) {
  const size_t first = scene.meshes.size();
  meshes_.resize(first + refiners_.size());
  for (size_t s = 0; s < refiners_.size(); ++s) {
    const SubdivisionSurface& surface = scene.subdivision_surfaces[s];
    const SubdivisionRefiner& refiner = *refiners_[s];
    if (surface.control_positions.size() != refiner.controlVertexCount() ||
        (!surface.control_positions_close.empty() && surface.control_positions_close.size() != refiner.controlVertexCount()))
      throw std::invalid_argument("subdivision surface '" + surface.name + "' changed its vertex count");
    TriangleMesh& mesh = meshes_[first + s];
    mesh.name = surface.name;
    mesh.material = surface.material;
    mesh.encloses_volume = surface.encloses_volume;
    mesh.deforming = true;
    mesh.indices = refiner.triangleIndices();
    mesh.uvs = refiner.refinedUvs();
    mesh.uv_indices = refiner.triangleUvIndices();
    refiner.evaluate(surface.control_positions, mesh.positions, mesh.normals);
    if (!surface.control_positions_close.empty())
      refiner.evaluate(surface.control_positions_close, mesh.positions_close, mesh.normals_close);
    else
      mesh.positions_close.clear(), mesh.normals_close.clear();
  }
}

void FrameScene::update(const SceneDescription& scene) {
  if (scene.meshes.size() + refiners_.size() != meshes_.size() || scene.subdivision_surfaces.size() != refiners_.size())
    throw std::invalid_argument("the scene's meshes changed between frames; make a new FrameScene");
  const auto subdivision_start = Clock::now();
  refineSubdivisionSurfaces(scene);
  timings_.subdivision_seconds = secondsSince(subdivision_start);

  const auto bvh_start = Clock::now();
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const TriangleMesh& next = scene.meshes[i];
    if (meshes_[i].transform) {
      if (!next.transform) throw std::invalid_argument("rigid part '" + next.name + "' lost its transform");
      meshes_[i].transform = next.transform;
      meshes_[i].transform_close = next.transform_close;
      bvh_->updateTransform(mesh_geometry_[i], meshes_[i]);
      continue;
    }
    if (!meshes_[i].deforming) continue;  // static meshes keep their first frame's positions
    if (next.positions.size() != meshes_[i].positions.size() || next.indices != meshes_[i].indices)
      throw std::invalid_argument("mesh '" + next.name + "' changed its topology between frames");
    checkMeshBuffers(next);
    meshes_[i].positions = next.positions;
    meshes_[i].positions_close = next.positions_close;
    meshes_[i].normals = next.normals;
    meshes_[i].normals_close = next.normals_close;
  }
  for (size_t i = 0; i < meshes_.size(); ++i)
    if (meshes_[i].deforming) bvh_->updateMeshPositions(mesh_geometry_[i], meshes_[i]);
  bvh_->commit();
  timings_.bvh_seconds = secondsSince(bvh_start);
  scene_.camera = scene.camera;
}

}  // namespace orator::render
