#pragma once
// The texels a triangle of the UV layout covers, for everything that paints or reads a texture
// over the template's skin (the texture extraction from a scan, the synthetic maps). The
// texture convention is rig/face/texture_image.h's: row 0 at v = 1, texel (row, column) centred
// at u = (column + ½) / width, v = 1 − (row + ½) / height.
#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>

namespace orator::rig {

// Calls visit(row, column, w) for each texel of a width × height texture whose centre lies in
// the triangle with corners at these uvs, w its barycentric weights of the three corners. A
// triangle with no area in the texture visits nothing.
template <typename Visit>
void forEachTexelInUvTriangle(const std::array<Eigen::Vector2f, 3>& uvs, int width, int height, Visit&& visit) {
  std::array<Eigen::Vector2f, 3> t;  // in texel units, rows down
  for (std::size_t k = 0; k < 3; ++k) t[k] = {uvs[k].x() * float(width), (1 - uvs[k].y()) * float(height)};
  const float area = (t[1] - t[0]).x() * (t[2] - t[0]).y() - (t[1] - t[0]).y() * (t[2] - t[0]).x();
  if (std::abs(area) < 1e-12f) return;
  const int c0 = std::max(0, int(std::floor(std::min({t[0].x(), t[1].x(), t[2].x()})))),
            c1 = std::min(width - 1, int(std::ceil(std::max({t[0].x(), t[1].x(), t[2].x()})))),
            r0 = std::max(0, int(std::floor(std::min({t[0].y(), t[1].y(), t[2].y()})))),
            r1 = std::min(height - 1, int(std::ceil(std::max({t[0].y(), t[1].y(), t[2].y()}))));
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      const Eigen::Vector2f q(float(c) + 0.5f, float(r) + 0.5f);
      const auto edge = [&](std::size_t a, std::size_t b) {
        return ((t[b] - t[a]).x() * (q - t[a]).y() - (t[b] - t[a]).y() * (q - t[a]).x()) / area;
      };
      const Eigen::Vector3f w(edge(1, 2), edge(2, 0), edge(0, 1));
      if (w.minCoeff() < 0) continue;
      visit(r, c, w);
    }
}

}  // namespace orator::rig
