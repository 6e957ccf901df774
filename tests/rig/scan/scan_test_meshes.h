// Analytic meshes to scan: a UV sphere, whose range is known everywhere.
#pragma once

#include "scan/mesh_scanning.h"

#include <cmath>

namespace orator::rig::test {

inline ScannedTriangles uvSphere(const Eigen::Vector3f& centre, float radius, int segments = 96) {
  ScannedTriangles mesh;
  const float pi = 3.14159265358979f;
  const int rings = segments / 2;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const float polar = pi * float(i) / float(rings), azimuth = 2 * pi * float(j) / float(segments);
      mesh.positions.push_back(centre + radius * Eigen::Vector3f(std::sin(polar) * std::sin(azimuth), std::cos(polar),
                                                                  std::sin(polar) * std::cos(azimuth)));
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int a = i * segments + j, b = i * segments + (j + 1) % segments, c = a + segments, d = b + segments;
      for (const std::array<int, 3>& t : {std::array<int, 3>{a, c, d}, std::array<int, 3>{a, d, b}}) {
        mesh.triangles.push_back(t);
        // Colour by height, so interpolation can be checked: red = y of the corner.
        std::array<Eigen::Vector3f, 3> colors;
        for (int k = 0; k < 3; ++k) colors[k] = {mesh.positions[std::size_t(t[k])].y(), 0.25f, 0.5f};
        mesh.cornerColors.push_back(colors);
      }
    }
  return mesh;
}

}  // namespace orator::rig::test
