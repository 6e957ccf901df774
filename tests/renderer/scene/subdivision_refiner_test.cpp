#include "scene/subdivision_refiner.h"

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

using namespace orator::render;

namespace {

// A unit cube as six quads, counter-clockwise seen from outside.
SubdivisionSurface cube(int level) {
  SubdivisionSurface s;
  s.name = "cube";
  for (int i = 0; i < 8; ++i) s.control_positions.push_back(Vec3(i & 1 ? 1.f : -1.f, i & 2 ? 1.f : -1.f, i & 4 ? 1.f : -1.f));
  s.face_vertex_counts.assign(6, 4);
  s.face_vertex_indices = {0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5};
  s.level = level;
  return s;
}

}  // namespace

TEST_CASE("subdivision: a cube refines to the expected counts and a closed triangle mesh", "[subdivision]") {
  const SubdivisionRefiner refiner(cube(2));
  // Level 2: 6 · 4² quads; V - E + F = 2 gives 98 vertices.
  CHECK(refiner.refinedVertexCount() == 98);
  CHECK(refiner.triangleIndices().size() == 6 * 16 * 2 * 3);
}

TEST_CASE("subdivision: limit points lie inside the control hull and normals point outwards", "[subdivision]") {
  const SubdivisionSurface surface = cube(3);
  const SubdivisionRefiner refiner(surface);
  std::vector<Vec3> positions, normals;
  refiner.evaluate(surface.control_positions, positions, normals);
  for (size_t i = 0; i < positions.size(); ++i) {
    REQUIRE(positions[i].cwiseAbs().maxCoeff() < 1.0f);
    REQUIRE(normals[i].norm() == Approx(1.0f));
    REQUIRE(normals[i].dot(positions[i]) > 0.0f);
  }
  // A Catmull-Clark cube's limit face centres sit at 5/9 of the half-width... at least well
  // inside, and its corners are rounded towards the centre.
  float nearest_corner = 10;
  for (const Vec3& p : positions) nearest_corner = std::min(nearest_corner, (p - Vec3(1, 1, 1)).norm());
  CHECK(nearest_corner > 0.5f);
}

TEST_CASE("subdivision: infinitely sharp creases keep a cube's edges", "[subdivision]") {
  SubdivisionSurface surface = cube(3);
  const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (const auto& e : edges) {
    surface.crease_edges.push_back({e[0], e[1]});
    surface.crease_sharpness.push_back(10.0f);
  }
  const SubdivisionRefiner refiner(surface);
  std::vector<Vec3> positions, normals;
  refiner.evaluate(surface.control_positions, positions, normals);
  float farthest = 0;
  for (const Vec3& p : positions) farthest = std::max(farthest, p.cwiseAbs().maxCoeff());
  CHECK(farthest == Approx(1.0f).margin(1e-4));  // the creased corners stay put
}

TEST_CASE("subdivision: deforming the control points moves the limit surface with them", "[subdivision]") {
  const SubdivisionSurface surface = cube(2);
  const SubdivisionRefiner refiner(surface);
  std::vector<Vec3> moved = surface.control_positions;
  for (Vec3& p : moved) p = 2.0f * p + Vec3(5, 0, 0);
  std::vector<Vec3> base, base_n, scaled, scaled_n;
  refiner.evaluate(surface.control_positions, base, base_n);
  refiner.evaluate(moved, scaled, scaled_n);
  for (size_t i = 0; i < base.size(); ++i) {
    REQUIRE(scaled[i].isApprox(2.0f * base[i] + Vec3(5, 0, 0), 1e-5f));
    REQUIRE(scaled_n[i].isApprox(base_n[i], 1e-4f));
  }
}

TEST_CASE("subdivision: unusable topology is refused with the surface's name", "[subdivision]") {
  SubdivisionSurface bad = cube(2);
  bad.face_vertex_indices[3] = 99;
  CHECK_THROWS_WITH(SubdivisionRefiner(bad), Catch::Contains("'cube'") && Catch::Contains("out of range"));
  SubdivisionSurface mismatched = cube(2);
  mismatched.face_vertex_counts.pop_back();
  CHECK_THROWS_WITH(SubdivisionRefiner(mismatched), Catch::Contains("disagree"));
}

namespace {

// An open band around the y axis, `segments` quads around and `rows` high, whose uvs run
// u = azimuth / 2π, v = height: the last column of quads meets the first at a seam where u
// jumps from 1 back to 0 (two uv values on the same vertices).
SubdivisionSurface band(int segments, int rows, int level) {
  SubdivisionSurface s;
  s.name = "band";
  s.level = level;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i < segments; ++i) {
      const float phi = 2 * float(M_PI) * float(i) / float(segments);
      s.control_positions.emplace_back(std::cos(phi), float(j) / float(rows), -std::sin(phi));
    }
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= segments; ++i) s.uvs.emplace_back(float(i) / float(segments), float(j) / float(rows));
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < segments; ++i) {
      const int a = j * segments + i, b = j * segments + (i + 1) % segments;
      s.face_vertex_counts.push_back(4);
      s.face_vertex_indices.insert(s.face_vertex_indices.end(), {a, b, b + segments, a + segments});
      const int ta = j * (segments + 1) + i, tb = ta + 1;
      s.uv_indices.insert(s.uv_indices.end(), {ta, tb, tb + segments + 1, ta + segments + 1});
    }
  return s;
}

}  // namespace

TEST_CASE("subdivision: texture coordinates are refined face-varying, follow the surface and keep their seam",
          "[subdivision][uv]") {
  const int segments = 16, rows = 4;
  const SubdivisionSurface surface = band(segments, rows, 2);
  const SubdivisionRefiner refiner(surface);
  std::vector<Vec3> positions, normals;
  refiner.evaluate(surface.control_positions, positions, normals);
  const auto& uvs = refiner.refinedUvs();
  const auto& corners = refiner.triangleIndices();
  const auto& uv_corners = refiner.triangleUvIndices();
  REQUIRE(uv_corners.size() == corners.size());
  int checked = 0;
  for (size_t t = 0; t < corners.size(); t += 3) {
    float u_min = 2, u_max = -1;
    for (size_t k = 0; k < 3; ++k) {
      const Vec2 uv = uvs[uv_corners[t + k]];
      u_min = std::min(u_min, uv.x());
      u_max = std::max(u_max, uv.x());
      // Away from the open edges, where position and uv follow different boundary rules, the
      // uv's v is the height and its u the azimuth.
      const Vec3 p = positions[corners[t + k]];
      if (p.y() > 0.3f && p.y() < 0.7f) {
        CHECK(uv.y() == Approx(p.y()).margin(0.01));
        float azimuth = std::atan2(-p.z(), p.x()) / (2 * float(M_PI));
        if (azimuth < 0) azimuth += 1;
        if (std::abs(azimuth - uv.x()) > 0.5f) azimuth = azimuth < 0.5f ? azimuth + 1 : azimuth - 1;  // the seam
        CHECK(uv.x() == Approx(azimuth).margin(0.01));
        ++checked;
      }
    }
    // No triangle spans the seam: a smeared seam would give one a u range near 1.
    CHECK(u_max - u_min < 2.0f / segments);
  }
  CHECK(checked > 100);
}

TEST_CASE("subdivision: uv indices that disagree with the faces are refused", "[subdivision][uv]") {
  SubdivisionSurface surface = band(8, 2, 1);
  surface.uv_indices.pop_back();
  CHECK_THROWS_WITH(SubdivisionRefiner(surface), Catch::Contains("one uv index per face corner"));
  surface = band(8, 2, 1);
  surface.uv_indices[3] = 999;
  CHECK_THROWS_WITH(SubdivisionRefiner(surface), Catch::Contains("uv index is out of range"));
}
