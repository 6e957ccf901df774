// Eyeballs of 2.4 cm (the adult axial length) with a flat iris (1.25 cm across) and pupil
// (0.35 cm) behind a cornea of 0.8 cm radius of curvature, which bulges 0.27 cm in front of the
// globe. The eyes look along +Z.
#include "template/head_parts.h"

#include "template/eye_uv_layout.h"
#include "template/head_proportions.h"

#include <cmath>

namespace orator::rig {
namespace {

namespace p = proportions;
constexpr float kPi = 3.14159265358979f;
constexpr int kSegments = 24;
constexpr float kPupilAngle = kPupilPolarAngle, kIrisAngle = kIrisPolarAngle;
constexpr float kCorneaRadius = 0.8f, kCorneaApex = 0.27f;

// The texture layout of a surface of revolution (eye_uv_layout.h): each ring's polar angle,
// and the side, +1 where the temple lies towards +X (the left eye), −1 for the right eye.
struct RevolvedUvs {
  std::vector<float> polar;
  float lateral = 1;
};

// A sphere-like surface of revolution about +Z: rings of (radius, z) from the front pole
// to, optionally, the back pole; fans at the poles, quads between. With `uvs`, per-vertex UVs;
// the back pole then has a vertex per segment, at the azimuth of its segment, since one UV
// there would stretch the last fan across the whole disc.
PartMesh revolve(const std::string& name, const Eigen::Vector3f& centre, const std::vector<Eigen::Vector2f>& rings,
                 const std::vector<std::string>& ringGroups, bool closeBack, const RevolvedUvs* uvs = nullptr) {
  PartMesh mesh;
  mesh.name = name;
  // φ = 0 towards the temple: the azimuth about +Z mirrored for the right eye.
  auto uvAt = [&](size_t ring, float a) { return eyeUv(uvs->polar[ring], uvs->lateral > 0 ? a : kPi - a); };
  mesh.positions.push_back(centre + Eigen::Vector3f(0, 0, rings.front().y()));
  if (uvs) mesh.uvs.push_back(uvAt(0, 0));
  for (size_t r = 1; r < rings.size() - (closeBack ? 1 : 0); ++r)
    for (int k = 0; k < kSegments; ++k) {
      const float a = 2 * kPi * k / kSegments;
      mesh.positions.push_back(centre +
                               Eigen::Vector3f(rings[r].x() * std::cos(a), rings[r].x() * std::sin(a), rings[r].y()));
      if (uvs) mesh.uvs.push_back(uvAt(r, a));
    }
  // The seam between k = kSegments − 1 and k = 0 needs no second column: the disc is
  // continuous in azimuth.
  auto ringVertex = [](size_t r, int k) { return 1 + int(r - 1) * kSegments + (k % kSegments); };
  const size_t lastRing = rings.size() - (closeBack ? 2 : 1);
  for (int k = 0; k < kSegments; ++k) {
    mesh.faces.push_back({0, ringVertex(1, k), ringVertex(1, k + 1)});
    mesh.faceGroups.push_back(ringGroups[0]);
  }
  for (size_t r = 1; r < lastRing; ++r)
    for (int k = 0; k < kSegments; ++k) {
      mesh.faces.push_back({ringVertex(r, k), ringVertex(r + 1, k), ringVertex(r + 1, k + 1), ringVertex(r, k + 1)});
      mesh.faceGroups.push_back(ringGroups[r]);
    }
  if (closeBack) {
    const Eigen::Vector3f back = centre + Eigen::Vector3f(0, 0, rings.back().y());
    const int pole = int(mesh.positions.size());
    mesh.positions.push_back(back);
    for (int k = 0; k < kSegments; ++k) {
      int corner = pole;
      if (uvs) {
        if (k > 0) mesh.positions.push_back(back);
        corner = pole + k;
        mesh.uvs.push_back(uvAt(rings.size() - 1, 2 * kPi * (float(k) + 0.5f) / kSegments));
      }
      mesh.faces.push_back({ringVertex(lastRing, k), corner, ringVertex(lastRing, k + 1)});
      mesh.faceGroups.push_back(ringGroups[lastRing]);
    }
  }
  return mesh;
}

PartMesh eyeball(const std::string& name, const Eigen::Vector3f& centre, float lateral) {
  const float R = p::kEyeballRadius;
  const float irisPlane = R * std::cos(kIrisAngle);
  std::vector<Eigen::Vector2f> rings;
  std::vector<std::string> groups;
  RevolvedUvs uvs;
  uvs.lateral = lateral;
  // Pupil and iris lie on the plane of the limbus, a little recessed at the pupil.
  for (float angle : {0.f, kPupilAngle * 0.5f, kPupilAngle, 0.3f, 0.43f, kIrisAngle}) {
    rings.emplace_back(R * std::sin(angle), irisPlane - (angle < kPupilAngle ? 0.02f : 0.f));
    // A ring's group is that of the band outside it: the band beyond the limbus is sclera, so
    // the iris is 1.25 cm across.
    groups.push_back(angle < kPupilAngle ? "pupil" : angle < kIrisAngle ? "iris" : "sclera");
    uvs.polar.push_back(angle);
  }
  for (int r = 1; r <= 12; ++r) {
    const float angle = kIrisAngle + (kPi - kIrisAngle) * r / 12;
    rings.emplace_back(R * std::sin(angle), R * std::cos(angle));
    groups.push_back("sclera");
    uvs.polar.push_back(angle);
  }
  return revolve(name, centre, rings, groups, true, &uvs);
}

// The cornea: a cap of a smaller sphere, reaching a little past the limbus into the sclera
// so that no gap opens between them.
PartMesh cornea(const std::string& name, const Eigen::Vector3f& centre) {
  const float R = p::kEyeballRadius, apex = R + kCorneaApex, offset = apex - kCorneaRadius;
  const float limbusZ = (R * R - kCorneaRadius * kCorneaRadius + offset * offset) / (2 * offset);
  const float edge = std::acos((limbusZ - offset) / kCorneaRadius) + 0.06f;
  std::vector<Eigen::Vector2f> rings;
  for (int r = 0; r <= 6; ++r) {
    const float angle = edge * r / 6;
    rings.emplace_back(kCorneaRadius * std::sin(angle), offset + kCorneaRadius * std::cos(angle));
  }
  return revolve(name, centre, rings, std::vector<std::string>(rings.size(), "cornea"), false);
}

// The centre of an opening: across, between its corners; up, between its lid midpoints, which
// lie above and below the pupil in the neutral face ("eyelids tangent to the iris").
Eigen::Vector3f openingCentre(const QuadMesh& skin, const SkinOpening& opening) {
  const size_t middle = opening.upper.size() / 2;
  const float x = 0.5f * (skin.positions[opening.upper.front()].x() + skin.positions[opening.upper.back()].x());
  const float y = 0.5f * (skin.positions[opening.upper[middle]].y() + skin.positions[opening.lower[middle]].y());
  return {x, y, skin.positions[opening.upper[middle]].z()};
}

}  // namespace

void placeEyes(const QuadMesh& skin, const SkinOpening& leftEye, const SkinOpening& rightEye, HeadParts& parts) {
  // The globe sits behind the opening, centred on it across and up; its depth is the
  // template's (the lids were shaped around it).
  auto centreBehind = [&](const SkinOpening& opening) {
    const Eigen::Vector3f c = openingCentre(skin, opening);
    return Eigen::Vector3f(c.x(), p::kEyeY, p::kEyeballZ);
  };
  parts.eyeballRadius = p::kEyeballRadius;
  parts.leftEyeCentre = centreBehind(leftEye);
  parts.rightEyeCentre = centreBehind(rightEye);
  parts.leftEyeball = eyeball("left_eyeball", parts.leftEyeCentre, 1);
  parts.rightEyeball = eyeball("right_eyeball", parts.rightEyeCentre, -1);
  parts.leftCornea = cornea("left_cornea", parts.leftEyeCentre);
  parts.rightCornea = cornea("right_cornea", parts.rightEyeCentre);
  const Eigen::Vector3f pupil(0, 0, p::kEyeballRadius * std::cos(kIrisAngle) - 0.02f);
  parts.leftPupil = parts.leftEyeCentre + pupil;
  parts.rightPupil = parts.rightEyeCentre + pupil;
}

}  // namespace orator::rig
