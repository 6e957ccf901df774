#pragma once
// Small scenes built in code for the renderer's tests.
#include <cmath>
#include <memory>

#include "description/scene_description.h"
#include "materials/diffuse_material.h"

namespace orator::test {

using render::Color;
using render::Vec3;

// A camera 50 cm above the origin looking straight down, +x to the right of its picture and
// -z up: for renders of a floor seen square-on. A long lens (`focal_length_mm`) sees only the
// middle of it.
inline render::Camera cameraLookingDown(float focal_length_mm = 50.0f) {
  render::Camera camera;
  camera.position = {0, 50, 0};
  camera.look_at = {0, 0, 0};
  camera.up = {0, 0, -1};
  camera.focal_length_mm = focal_length_mm;
  return camera;
}

// A square in the plane y = `height`, facing +Y.
inline render::TriangleMesh floorQuad(float half_size, float height = 0.0f, int material = 0) {
  render::TriangleMesh mesh;
  mesh.name = "floor";
  mesh.positions = {{-half_size, height, -half_size},
                    {half_size, height, -half_size},
                    {half_size, height, half_size},
                    {-half_size, height, half_size}};
  mesh.indices = {0, 2, 1, 0, 3, 2};
  mesh.material = material;
  return mesh;
}

// A UV sphere with smooth normals, wound counter-clockwise seen from outside.
inline render::TriangleMesh uvSphere(const Vec3& center, float radius, int rings = 48, int segments = 96,
                                     int material = 0) {
  render::TriangleMesh mesh;
  mesh.name = "sphere";
  for (int j = 0; j <= rings; ++j) {
    const float theta = float(M_PI) * float(j) / float(rings);
    for (int i = 0; i <= segments; ++i) {
      const float phi = 2.0f * float(M_PI) * float(i) / float(segments);
      const Vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      mesh.positions.push_back(center + radius * n);
      mesh.normals.push_back(n);
    }
  }
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      const std::uint32_t a = std::uint32_t(j * (segments + 1) + i), b = a + 1, c = a + std::uint32_t(segments + 1),
                          d = c + 1;
      mesh.indices.insert(mesh.indices.end(), {a, b, c, b, d, c});  // counter-clockwise seen from outside
    }
  mesh.material = material;
  return mesh;
}

inline std::shared_ptr<const render::Material> diffuse(float albedo) {
  return std::make_shared<render::DiffuseMaterial>(Color::Constant(albedo));
}

}  // namespace orator::test
