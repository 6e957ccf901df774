// The SYNTHETIC eye maps (rig/synthetic/procedural_eye_maps.h) in the eyeballs' polar layout.
#include "synthetic/procedural_eye_maps.h"

#include "template/eye_uv_layout.h"

#include <catch2/catch.hpp>

using namespace orator::rig;

namespace {

float luminance(const Eigen::Vector3f& c) { return 0.2126f * c.x() + 0.7152f * c.y() + 0.0722f * c.z(); }

// The mean over a ring of the layout at polar angle θ, or over an arc of it.
Eigen::Vector3f meanAt(const TextureImage& map, float polar, float fromAzimuth = 0, float toAzimuth = 6.2832f) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  constexpr int kSamples = 360;
  for (int k = 0; k < kSamples; ++k)
    sum += map.sample(eyeUv(polar, fromAzimuth + (toAzimuth - fromAzimuth) * (float(k) + 0.5f) / kSamples));
  return sum / float(kSamples);
}

}  // namespace

TEST_CASE("eye layout: eyeUv and eyeDirectionAt are each other's inverse", "[textures]") {
  for (float polar : {0.1f, 0.5f, 1.5f, 3.0f})
    for (float azimuth : {-3.f, -1.f, 0.f, 2.f}) {
      const EyeDirection d = eyeDirectionAt(eyeUv(polar, azimuth));
      CHECK(d.polar == Approx(polar).margin(1e-5));
      CHECK(d.azimuth == Approx(azimuth).margin(1e-5));
    }
}

TEST_CASE("iris map: a black pupil, the iris's colour, a darker limbal ring", "[textures]") {
  const Eigen::Vector3f blue(0.23f, 0.33f, 0.42f), brown(0.30f, 0.16f, 0.07f);
  const TextureImage map = irisMap(blue, 256);
  CHECK(irisMap(blue, 256).texels == map.texels);
  const float pupil = luminance(map.sample({0.5f, 0.5f}));
  const Eigen::Vector3f middle = meanAt(map, 0.62f * kIrisPolarAngle);
  const Eigen::Vector3f limbus = meanAt(map, 0.99f * kIrisPolarAngle);
  CHECK(pupil < 0.02f);
  CHECK(luminance(middle) > 5 * pupil);
  CHECK(luminance(limbus) < 0.7f * luminance(middle));
  // The colour is the spec's: blue stays bluer than brown.
  const Eigen::Vector3f brownMiddle = meanAt(irisMap(brown, 256), 0.62f * kIrisPolarAngle);
  CHECK(middle.z() / middle.x() > 1.5f);
  CHECK(brownMiddle.x() / brownMiddle.z() > 3.f);
  // Radial fibres: the iris varies around the ring.
  float lowest = 1, highest = 0;
  for (int k = 0; k < 90; ++k) {
    const float l = luminance(map.sample(eyeUv(0.75f * kIrisPolarAngle, 0.0698f * float(k))));
    lowest = std::min(lowest, l), highest = std::max(highest, l);
  }
  CHECK(highest > 1.2f * lowest);
}

TEST_CASE("sclera map: off-white, redder towards the corners than above and below the iris", "[textures]") {
  const TextureImage map = scleraMap(256);
  CHECK(scleraMap(256).texels == map.texels);
  const float visible = 1.2f;  // the polar angle at the lids' opening, about
  const Eigen::Vector3f corners = 0.5f * (meanAt(map, visible, -0.3f, 0.3f) + meanAt(map, visible, 2.84f, 3.44f));
  const Eigen::Vector3f above = meanAt(map, visible, 1.27f, 1.87f);
  CHECK(luminance(above) > 0.6f);
  CHECK(luminance(above) < 0.85f);
  CHECK(corners.x() / corners.sum() > above.x() / above.sum() + 0.01f);
}
