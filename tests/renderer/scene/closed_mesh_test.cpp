#include "scene/closed_mesh.h"

#include <catch2/catch.hpp>

using orator::render::isClosedMesh;

namespace {

// A tetrahedron, each face counter-clockwise seen from outside.
const std::vector<std::uint32_t> kTetrahedron = {0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3};

}  // namespace

TEST_CASE("a closed, consistently wound mesh encloses a volume", "[scene][subsurface]") {
  CHECK(isClosedMesh(kTetrahedron));
}

TEST_CASE("a mesh with a hole, a flipped face or nothing does not", "[scene][subsurface]") {
  std::vector<std::uint32_t> open(kTetrahedron.begin(), kTetrahedron.end() - 3);
  CHECK_FALSE(isClosedMesh(open));
  std::vector<std::uint32_t> flipped = kTetrahedron;
  std::swap(flipped[0], flipped[1]);
  CHECK_FALSE(isClosedMesh(flipped));
  CHECK_FALSE(isClosedMesh({}));
}
