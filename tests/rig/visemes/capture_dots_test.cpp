// The 116 dot sites of Fig. 9 (capture_dots.h) on the head template.
#include <catch2/catch.hpp>
#include <map>
#include <set>

#include "visemes/capture_dots.h"

using namespace orator::rig;

TEST_CASE("capture dots: 116 distinct, named, mirror-symmetric sites on the lower face", "[visemes][corpus]") {
  const HeadTemplate head = makeHeadTemplate();
  const std::vector<CaptureDot> dots = captureDotSites(head);
  REQUIRE(dots.size() == size_t(kCaptureDotCount));
  CHECK(dotVertices(dots).size() == dots.size());
  CHECK(captureDotSites(head).front().vertex == dots.front().vertex);  // deterministic

  std::set<int> vertices;
  std::map<std::string, int> byName;
  for (const CaptureDot& dot : dots) {
    REQUIRE(dot.vertex >= 0);
    REQUIRE(size_t(dot.vertex) < head.skin.positions.size());
    vertices.insert(dot.vertex);
    CHECK(byName.emplace(dot.name, dot.vertex).second);
  }
  CHECK(vertices.size() == dots.size());

  // The lips, cheeks, chin and nose wings: below the eyes (y = 0 at the pupils), in front of the
  // ears (z = 0); midline dots on X = 0, each left dot mirrored by its right one.
  const float noseTipY = head.skin.positions[size_t(head.featurePoints.at("9.3"))].y();
  int lips = 0;
  for (const CaptureDot& dot : dots) {
    INFO(dot.name);
    const Eigen::Vector3f p = head.skin.positions[size_t(dot.vertex)];
    CHECK(p.y() < noseTipY + 1.5f);
    CHECK(p.z() > 0.f);
    lips += dot.name.rfind("lip_", 0) == 0;
    const std::string suffix = dot.name.substr(dot.name.rfind('_') + 1);
    if (suffix == "m") CHECK(std::abs(p.x()) < 1e-4f);
    if (suffix[0] == 'l') {
      CHECK(p.x() > 0.f);
      const std::string mirror = dot.name.substr(0, dot.name.rfind('_') + 1) + "r" + suffix.substr(1);
      REQUIRE(byName.count(mirror));
      const Eigen::Vector3f q = head.skin.positions[size_t(byName[mirror])];
      CHECK((q - Eigen::Vector3f(-p.x(), p.y(), p.z())).norm() < 1e-4f);
    }
  }
  CHECK(lips >= 30);  // dense on the lips, as in Fig. 9
}
