// The SYNTHETIC teeth map (rig/synthetic/procedural_teeth_map.h).
#include "synthetic/procedural_teeth_map.h"

#include <catch2/catch.hpp>

using namespace orator::rig;

TEST_CASE("teeth map: yellower at the gum line, greyer and bluer at the front teeth's edges", "[textures]") {
  const TextureImage map = teethMap(256, 64);
  CHECK(teethMap(256, 64).texels == map.texels);
  const float centralIncisor = 7.5f / 16, molar = 0.5f / 16;
  const Eigen::Vector3f gumLine = map.sample({centralIncisor, 0.03f}), crown = map.sample({centralIncisor, 0.55f}),
                        edge = map.sample({centralIncisor, 0.97f}), molarEdge = map.sample({molar, 0.97f});
  auto yellowness = [](const Eigen::Vector3f& c) { return c.x() / c.z(); };
  CHECK(yellowness(gumLine) > yellowness(crown) + 0.1f);
  CHECK(edge.z() / edge.x() > crown.z() / crown.x() + 0.1f);
  CHECK(edge.sum() < crown.sum());
  CHECK(yellowness(molarEdge) > yellowness(edge) + 0.1f);  // no incisal translucency at the back
  for (const Eigen::Vector3f& t : map.texels) {
    REQUIRE(t.minCoeff() >= 0.02f);
    REQUIRE(t.maxCoeff() <= 0.9f);
  }
}
