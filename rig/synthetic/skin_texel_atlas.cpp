#include "synthetic/skin_texel_atlas.h"

#include "template/uv_triangle_raster.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <deque>

namespace orator::rig {
namespace {

SkinTriangleFrame frameOf(const QuadMesh& skin, std::size_t face, const std::array<int, 3>& corners) {
  SkinTriangleFrame frame;
  std::array<Eigen::Vector3f, 3> p;
  std::array<Eigen::Vector2f, 3> t;
  for (int k = 0; k < 3; ++k) {
    frame.vertices[std::size_t(k)] = skin.faces[face][std::size_t(corners[std::size_t(k)])];
    p[std::size_t(k)] = skin.positions[std::size_t(frame.vertices[std::size_t(k)])];
    t[std::size_t(k)] = skin.uvs[std::size_t(skin.faceUvs[face][std::size_t(corners[std::size_t(k)])])];
  }
  // ∂P/∂u and ∂P/∂v from the two edges: [e1 e2] = [∂P/∂u ∂P/∂v] [d1 d2].
  const Eigen::Vector3f e1 = p[1] - p[0], e2 = p[2] - p[0];
  const Eigen::Vector2f d1 = t[1] - t[0], d2 = t[2] - t[0];
  const float det = d1.x() * d2.y() - d2.x() * d1.y();
  frame.normal = e1.cross(e2).normalized();
  if (std::abs(det) < 1e-12f) {
    frame.tangent = e1.normalized();
    frame.bitangent = frame.normal.cross(frame.tangent);
    return frame;
  }
  const Eigen::Vector3f dPdu = (e1 * d2.y() - e2 * d1.y()) / det, dPdv = (e2 * d1.x() - e1 * d2.x()) / det;
  frame.cmPerU = dPdu.norm();
  frame.cmPerV = dPdv.norm();
  frame.tangent = dPdu / frame.cmPerU;
  frame.bitangent = dPdv / frame.cmPerV;
  return frame;
}

}  // namespace

SkinTexelAtlas makeSkinTexelAtlas(const QuadMesh& skin, int width, int height) {
  SkinTexelAtlas atlas;
  atlas.width = width;
  atlas.height = height;
  atlas.texels.assign(std::size_t(width) * std::size_t(height), SkinTexel{});
  for (std::size_t f = 0; f < skin.faces.size(); ++f)
    for (int half = 0; half < 2; ++half) {
      const std::array<int, 3> corners = half == 0 ? std::array<int, 3>{0, 1, 2} : std::array<int, 3>{0, 2, 3};
      const int triangle = int(atlas.triangles.size());
      atlas.triangles.push_back(frameOf(skin, f, corners));
      std::array<Eigen::Vector2f, 3> uv;
      for (std::size_t k = 0; k < 3; ++k) uv[k] = skin.uvs[std::size_t(skin.faceUvs[f][std::size_t(corners[k])])];
      forEachTexelInUvTriangle(uv, width, height, [&](int r, int c, const Eigen::Vector3f& w) {
        SkinTexel& texel = atlas.texels[std::size_t(r) * std::size_t(width) + std::size_t(c)];
        if (texel.inChart) return;  // shared edges: the first triangle keeps the texel
        texel = {triangle, w, true};
      });
    }

  std::deque<std::size_t> frontier;
  for (std::size_t i = 0; i < atlas.texels.size(); ++i)
    if (atlas.texels[i].inChart) frontier.push_back(i);
  std::vector<bool> reached(atlas.texels.size());
  for (std::size_t i : frontier) reached[i] = true;
  while (!frontier.empty()) {
    const std::size_t i = frontier.front();
    frontier.pop_front();
    const int r = int(i / std::size_t(width)), c = int(i % std::size_t(width));
    for (const auto [dr, dc] : {std::array<int, 2>{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
      const int rr = r + dr, cc = c + dc;
      if (rr < 0 || rr >= height || cc < 0 || cc >= width) continue;
      const std::size_t j = std::size_t(rr) * std::size_t(width) + std::size_t(cc);
      if (reached[j]) continue;
      reached[j] = true;
      atlas.texels[j] = atlas.texels[i];
      atlas.texels[j].inChart = false;
      frontier.push_back(j);
    }
  }
  return atlas;
}

}  // namespace orator::rig
