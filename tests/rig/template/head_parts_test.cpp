// §IV-B: eyeballs in the eye openings, teeth and gums behind the lips, the tongue in the mouth,
// none of them poking through the skin.
#include "template/head_template.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>

using namespace orator::rig;

namespace {

const HeadTemplate& head() {
  static const HeadTemplate h = makeHeadTemplate();
  return h;
}

// The front of the skin at (x, y): the largest z of the skin faces whose XY footprint holds
// the point, or -inf if none does. Used to say "behind the skin" for points inside the face.
float skinFrontZ(float x, float y) {
  const QuadMesh& skin = head().skin;
  float front = -1e9f;
  for (const auto& f : skin.faces) {
    float lowX = 1e9f, highX = -1e9f, lowY = 1e9f, highY = -1e9f, z = -1e9f;
    for (int v : f) {
      const Eigen::Vector3f& p = skin.positions[v];
      lowX = std::min(lowX, p.x()), highX = std::max(highX, p.x());
      lowY = std::min(lowY, p.y()), highY = std::max(highY, p.y());
      z = std::max(z, p.z());
    }
    if (x >= lowX && x <= highX && y >= lowY && y <= highY && z > 0) front = std::max(front, z);
  }
  return front;
}

Eigen::Vector3f openingCentre(const SkinOpening& o) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (int v : o.upper) sum += head().skin.positions[v];
  for (int v : o.lower) sum += head().skin.positions[v];
  return sum / float(o.upper.size() + o.lower.size());
}

}  // namespace

TEST_CASE("eyeballs are 2.4 cm globes centred behind the eye openings") {
  const HeadParts& parts = head().parts;
  CHECK(2 * parts.eyeballRadius == Approx(2.4f).margin(0.1f));
  for (auto [centre, opening, ball] : {std::tuple{parts.leftEyeCentre, head().leftEyeOpening, &parts.leftEyeball},
                                       std::tuple{parts.rightEyeCentre, head().rightEyeOpening, &parts.rightEyeball}}) {
    const Eigen::Vector3f c = openingCentre(opening);
    CHECK(centre.x() == Approx(c.x()).margin(0.2f));
    CHECK(centre.y() == Approx(c.y()).margin(0.3f));
    CHECK(centre.z() < c.z());
    double radius = 0;
    for (const auto& p : ball->positions) radius = std::max(radius, double((p - centre).norm()));
    CHECK(radius == Approx(parts.eyeballRadius).margin(1e-4));
  }
  CHECK(parts.leftEyeCentre.x() == Approx(-parts.rightEyeCentre.x()));
}

TEST_CASE("each eyeball has sclera, iris and pupil; the cornea is its own surface in front") {
  const HeadParts& parts = head().parts;
  std::set<std::string> groups(parts.leftEyeball.faceGroups.begin(), parts.leftEyeball.faceGroups.end());
  CHECK(groups == std::set<std::string>{"sclera", "iris", "pupil"});
  float apex = -1e9f;
  for (const auto& p : parts.leftCornea.positions) apex = std::max(apex, p.z());
  CHECK(apex > parts.leftEyeCentre.z() + parts.eyeballRadius + 0.15f);
  CHECK(parts.leftPupil.z() < apex);
}

TEST_CASE("the eyeballs lie behind the lids except where the opening shows them") {
  const HeadParts& parts = head().parts;
  int through = 0;
  for (const auto& p : parts.leftEyeball.positions) {
    // Points more than 50° off the gaze are hidden behind skin.
    if ((p - parts.leftEyeCentre).normalized().z() > std::cos(0.87f)) continue;
    const float front = skinFrontZ(p.x(), p.y());
    if (front > -1e8f && p.z() > front) ++through;
  }
  CHECK(through == 0);
}

TEST_CASE("teeth, gums and tongue are inside the mouth, behind the lips") {
  const HeadTemplate& h = head();
  float seamZ = 1e9f;
  for (int v : h.lipSeam.upper) seamZ = std::min(seamZ, h.skin.positions[v].z());
  const float seamMiddleZ = h.skin.positions[h.lipSeam.upper[h.lipSeam.upper.size() / 2]].z();
  for (const PartMesh* part :
       {&h.parts.upperTeeth, &h.parts.lowerTeeth, &h.parts.upperGum, &h.parts.lowerGum, &h.parts.tongue}) {
    INFO(part->name);
    int outside = 0;
    for (const auto& p : part->positions) {
      if (p.z() > seamMiddleZ - 0.1f) ++outside;
      const float front = skinFrontZ(p.x(), p.y());
      if (front < -1e8f || p.z() > front - 0.1f) ++outside;
    }
    CHECK(outside == 0);
  }
  std::set<std::string> teeth(h.parts.upperTeeth.faceGroups.begin(), h.parts.upperTeeth.faceGroups.end());
  CHECK(teeth.size() == 16);
  CHECK(teeth.count("tooth_11") == 1);
  CHECK(teeth.count("tooth_28") == 1);
}

TEST_CASE("upper teeth sit above the seam's height, lower teeth below, the tongue under the upper teeth") {
  const HeadTemplate& h = head();
  const float seamY = h.skin.positions[h.lipSeam.upper[h.lipSeam.upper.size() / 2]].y();
  float upperLowest = 1e9f, lowerHighest = -1e9f, tongueHighest = -1e9f;
  for (const auto& p : h.parts.upperTeeth.positions) upperLowest = std::min(upperLowest, p.y());
  for (const auto& p : h.parts.lowerTeeth.positions) lowerHighest = std::max(lowerHighest, p.y());
  for (const auto& p : h.parts.tongue.positions) tongueHighest = std::max(tongueHighest, p.y());
  CHECK(upperLowest == Approx(seamY - 0.1f).margin(0.05f));
  CHECK(lowerHighest == Approx(seamY - 0.15f).margin(0.05f));
  CHECK(tongueHighest < seamY);
}

TEST_CASE("eyeball UVs: a polar disc about the optical axis, the iris near its centre, the temple at u > 1/2") {
  const HeadParts& parts = head().parts;
  for (const PartMesh* ball : {&parts.leftEyeball, &parts.rightEyeball}) {
    REQUIRE(ball->uvs.size() == ball->positions.size());
    for (const Eigen::Vector2f& uv : ball->uvs) {
      CHECK(uv.minCoeff() >= 0);
      CHECK(uv.maxCoeff() <= 1);
    }
    // θ / π = 2 |uv − centre|: the iris and pupil lie within the iris's polar angle, 0.55.
    for (std::size_t f = 0; f < ball->faces.size(); ++f) {
      if (ball->faceGroups[f] == "sclera") continue;
      for (int v : ball->faces[f])
        CHECK(2 * (ball->uvs[std::size_t(v)] - Eigen::Vector2f(0.5f, 0.5f)).norm() * 3.14159265f <= 0.5501f);
    }
  }
  // The vertex of either eye farthest towards its temple has u > ½, the one nearest the nose u < ½.
  auto extreme = [](const PartMesh& ball, float towardsX) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < ball.positions.size(); ++i)
      if (towardsX * ball.positions[i].x() > towardsX * ball.positions[best].x()) best = i;
    return ball.uvs[best];
  };
  CHECK(extreme(parts.leftEyeball, 1).x() > 0.6f);
  CHECK(extreme(parts.leftEyeball, -1).x() < 0.4f);
  CHECK(extreme(parts.rightEyeball, -1).x() > 0.6f);
  CHECK(extreme(parts.rightEyeball, 1).x() < 0.4f);
  // Up is up on both.
  std::size_t top = 0;
  for (std::size_t i = 0; i < parts.leftEyeball.positions.size(); ++i)
    if (parts.leftEyeball.positions[i].y() > parts.leftEyeball.positions[top].y()) top = i;
  CHECK(parts.leftEyeball.uvs[top].y() > 0.6f);
}

TEST_CASE("teeth UVs: a sixteenth of u per tooth from the right molar to the left, v from the gum line") {
  const HeadParts& parts = head().parts;
  for (const PartMesh* teeth : {&parts.upperTeeth, &parts.lowerTeeth}) {
    REQUIRE(teeth->uvs.size() == teeth->positions.size());
    const bool upper = teeth == &parts.upperTeeth;
    for (std::size_t i = 0; i < teeth->positions.size(); ++i) {
      const Eigen::Vector2f uv = teeth->uvs[i];
      CHECK(uv.minCoeff() >= 0);
      CHECK(uv.maxCoeff() <= 1);
      // Left (+X) of the midline, u ≥ ½; the central incisors meet at u = ½.
      CHECK(teeth->positions[i].x() * (uv.x() - 0.5f) >= 0);
    }
    // The gum line is up for the upper teeth, down for the lower: the highest vertex of an upper
    // tooth has v = 0.
    std::size_t top = 0;
    for (std::size_t i = 0; i < teeth->positions.size(); ++i)
      if (teeth->positions[i].y() > teeth->positions[top].y()) top = i;
    CHECK(teeth->uvs[top].y() == (upper ? 0.f : 1.f));
  }
}
