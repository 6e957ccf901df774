// Which point of the skin each texel of a map in the template's UV layout shows
// (docs/head-template.md, "UVs"; texel convention of face/texture_image.h): the skin's quads
// rasterised in UV space, each split into the triangles (0, 1, 2) and (0, 2, 3), so that a
// procedural map can evaluate anything defined on the surface (a position, a per-vertex mask)
// at every texel. Texels outside the charts copy their nearest chart texel (a breadth-first
// flood, 4-neighbours, in row-major order: deterministic), so the MIP levels of a map made
// from them do not bleed in the background at the charts' edges.
#pragma once

#include "template/head_template.h"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace orator::rig {

struct SkinTexel {
  int triangle = -1;          // face · 2 + half; −1 only if the atlas has no charts at all
  Eigen::Vector3f weights{};  // barycentric, of the triangle's three corners
  bool inChart = false;       // false: copied from the nearest texel that is
};

// The surface frame of one triangle of the skin: the tangent is the direction of increasing
// u, the bitangent of increasing v (unit vectors, not necessarily orthogonal), the normal the
// outward unit normal; with |∂P/∂u| and |∂P/∂v| in cm per unit of UV.
struct SkinTriangleFrame {
  std::array<int, 3> vertices{};
  Eigen::Vector3f tangent, bitangent, normal;
  float cmPerU = 0, cmPerV = 0;
};

struct SkinTexelAtlas {
  int width = 0, height = 0;
  std::vector<SkinTexel> texels;  // row-major, row 0 at v = 1
  std::vector<SkinTriangleFrame> triangles;

  const SkinTexel& at(int row, int column) const {
    return texels[std::size_t(row) * std::size_t(width) + std::size_t(column)];
  }
  // A per-vertex quantity at the texel, interpolated over its triangle.
  template <class T>
  T interpolate(const SkinTexel& texel, const std::vector<T>& perVertex) const {
    const std::array<int, 3>& v = triangles[std::size_t(texel.triangle)].vertices;
    return texel.weights.x() * perVertex[std::size_t(v[0])] + texel.weights.y() * perVertex[std::size_t(v[1])] +
           texel.weights.z() * perVertex[std::size_t(v[2])];
  }
};

SkinTexelAtlas makeSkinTexelAtlas(const QuadMesh& skin, int width, int height);

}  // namespace orator::rig
