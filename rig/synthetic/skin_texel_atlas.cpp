#include "synthetic/skin_texel_atlas.h"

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
      std::array<Eigen::Vector2f, 3> uv;  // in texel units, y down
      for (std::size_t k = 0; k < 3; ++k) {
        const Eigen::Vector2f t = skin.uvs[std::size_t(skin.faceUvs[f][std::size_t(corners[k])])];
        uv[k] = {t.x() * float(width), (1 - t.y()) * float(height)};
      }
      const float area = (uv[1] - uv[0]).x() * (uv[2] - uv[0]).y() - (uv[1] - uv[0]).y() * (uv[2] - uv[0]).x();
      if (std::abs(area) < 1e-12f) continue;
      const int c0 = std::max(0, int(std::floor(std::min({uv[0].x(), uv[1].x(), uv[2].x()})))),
                c1 = std::min(width - 1, int(std::ceil(std::max({uv[0].x(), uv[1].x(), uv[2].x()})))),
                r0 = std::max(0, int(std::floor(std::min({uv[0].y(), uv[1].y(), uv[2].y()})))),
                r1 = std::min(height - 1, int(std::ceil(std::max({uv[0].y(), uv[1].y(), uv[2].y()}))));
      for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c) {
          const Eigen::Vector2f q(float(c) + 0.5f, float(r) + 0.5f);
          const auto edge = [&](std::size_t a, std::size_t b) {
            return ((uv[b] - uv[a]).x() * (q - uv[a]).y() - (uv[b] - uv[a]).y() * (q - uv[a]).x()) / area;
          };
          const float w0 = edge(1, 2), w1 = edge(2, 0), w2 = edge(0, 1);
          if (w0 < 0 || w1 < 0 || w2 < 0) continue;
          SkinTexel& texel = atlas.texels[std::size_t(r) * std::size_t(width) + std::size_t(c)];
          if (texel.inChart) continue;  // shared edges: the first triangle keeps the texel
          texel = {triangle, {w0, w1, w2}, true};
        }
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
