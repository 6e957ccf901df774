// Teeth, gums and tongue, placed from the lip seam: the arch's front lies just behind the
// seam's midpoint and its width follows the mouth (§IV-B: "size of the teeth will adapt to the
// new size of the mouth interior"). Teeth are numbered in FDI notation (11–18 upper right …
// 41–48 lower right; the character's right is −X). Tooth sizes are adult means, in cm.
#include "template/head_parts.h"

#include "template/shape_functions.h"

#include <Eigen/Geometry>
#include <cmath>
#include <iterator>
#include <string>
#include <utility>

namespace orator::rig {
namespace {

constexpr float kPi = 3.14159265358979f;

struct ToothSize {
  float width, thickness, height;
};
// Central incisor to third molar.
const ToothSize kUpperTeeth[8] = {{0.85f, 0.7f, 1.05f}, {0.66f, 0.62f, 0.9f}, {0.76f, 0.8f, 1.0f},
                                  {0.7f, 0.9f, 0.8f},   {0.66f, 0.9f, 0.75f}, {1.0f, 1.05f, 0.7f},
                                  {0.92f, 1.0f, 0.65f}, {0.85f, 0.95f, 0.6f}};
const ToothSize kLowerTeeth[8] = {{0.53f, 0.6f, 0.9f},   {0.58f, 0.62f, 0.9f},  {0.68f, 0.75f, 0.95f},
                                  {0.7f, 0.8f, 0.8f},    {0.72f, 0.85f, 0.75f}, {1.1f, 1.0f, 0.7f},
                                  {1.05f, 0.95f, 0.65f}, {1.0f, 0.9f, 0.6f}};

// The dental arch as a half ellipse in the horizontal plane, sampled by arc length from the
// midline (s = 0) towards +X.
struct Arch {
  Eigen::Vector3f front;  // midline point of the labial surface
  float halfWidth, depth;

  Eigen::Vector3f at(float psi) const {
    return front + Eigen::Vector3f(halfWidth * std::sin(psi), 0, -depth * (1 - std::cos(psi)));
  }
  // The angle psi at arc length s from the midline.
  float angleAt(float s) const {
    float length = 0, psi = 0;
    const float step = 0.001f;
    while (length < s && psi < kPi) {
      length += (at(psi + step) - at(psi)).norm();
      psi += step;
    }
    return psi;
  }
  Eigen::Vector3f tangent(float psi) const { return (at(psi + 0.01f) - at(psi)).normalized(); }
  Eigen::Vector3f outward(float psi) const { return tangent(psi).cross(Eigen::Vector3f::UnitY()).normalized(); }
};

// A tooth's texture coordinates (docs/head-template.md, "UVs"): u across the arch, one
// sixteenth per tooth from the character's right molar (0) to the left one (1); v from the
// gum line (0) to the biting edge (1).
struct ToothUvs {
  float slotStart = 0, slotEnd = 0;  // u at the box's −along and +along faces
  bool upper = true;                 // the gum line is the box's top
};

void addBox(PartMesh& mesh, const std::string& group, const Eigen::Vector3f& centre, const Eigen::Vector3f& along,
            const Eigen::Vector3f& out, const Eigen::Vector3f& size, const ToothUvs* uvs = nullptr) {
  const Eigen::Vector3f up = Eigen::Vector3f::UnitY();
  const int first = int(mesh.positions.size());
  for (int k = 0; k < 8; ++k) {
    const float a = (k & 1) ? 0.5f : -0.5f, o = (k & 2) ? 0.5f : -0.5f, u = (k & 4) ? 0.5f : -0.5f;
    mesh.positions.push_back(centre + a * size.x() * along + o * size.y() * out + u * size.z() * up);
    if (uvs) mesh.uvs.emplace_back(a < 0 ? uvs->slotStart : uvs->slotEnd, (u > 0) == uvs->upper ? 0.f : 1.f);
  }
  // Each face lists its corners counter-clockwise seen from outside for a right-handed frame
  // (along, out, up); the mirrored half flips them.
  const bool rightHanded = along.cross(out).dot(up) > 0;
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    std::vector<int> face = {first + q[0], first + q[1], first + q[2], first + q[3]};
    if (!rightHanded) std::swap(face[1], face[3]);
    mesh.faces.push_back(face);
    mesh.faceGroups.push_back(group);
  }
}

// One arch of 16 teeth. Upper crowns hang down from the gum to 1 mm below the seam (a small
// overbite); lower crowns stand up from their gum to 1.5 mm below the seam, inside the upper arch.
PartMesh teeth(const std::string& name, const Arch& arch, const ToothSize* sizes, bool upper) {
  PartMesh mesh;
  mesh.name = name;
  for (int side : {1, -1}) {
    float s = 0;
    for (int t = 0; t < 8; ++t) {
      const ToothSize& size = sizes[t];
      const float psi = arch.angleAt(s + size.width / 2);
      s += size.width;
      const Eigen::Vector3f base = arch.at(psi);
      Eigen::Vector3f along = arch.tangent(psi), out = arch.outward(psi);
      Eigen::Vector3f centre = base - out * (size.thickness / 2);
      centre.y() += upper ? -0.1f + size.height / 2 : -0.15f - size.height / 2;
      if (side < 0) {
        centre.x() = -centre.x();
        along.x() = -along.x();
        out.x() = -out.x();
      }
      // FDI: quadrant 1 upper right, 2 upper left, 3 lower left, 4 lower right.
      const int quadrant = upper ? (side < 0 ? 1 : 2) : (side > 0 ? 3 : 4);
      // Along points away from the midline on both sides.
      const ToothUvs uvs = side > 0 ? ToothUvs{float(8 + t) / 16, float(9 + t) / 16, upper}
                                    : ToothUvs{float(8 - t) / 16, float(7 - t) / 16, upper};
      addBox(mesh, "tooth_" + std::to_string(quadrant * 10 + t + 1), centre, along * 0.94f, out,
             {size.width, size.thickness, size.height}, &uvs);
    }
  }
  return mesh;
}

// A gum: a ridge swept along the whole arch, covering the roots, open at the back.
PartMesh gum(const std::string& name, const Arch& arch, bool upper) {
  PartMesh mesh;
  mesh.name = name;
  const float sign = upper ? 1.f : -1.f;
  // Cross-section (outward offset, height above the seam for the upper gum), labial to lingual.
  const float section[5][2] = {{0.12f, 0.45f}, {0.18f, 1.2f}, {-0.45f, 1.5f}, {-1.05f, 1.2f}, {-1.0f, 0.45f}};
  const float end = arch.angleAt(6.2f);
  const int samples = 25;
  for (int i = 0; i < samples; ++i) {
    const float psi = -end + 2 * end * i / (samples - 1);
    const Eigen::Vector3f base = arch.at(std::fabs(psi));
    Eigen::Vector3f c(psi < 0 ? -base.x() : base.x(), base.y(), base.z());
    Eigen::Vector3f out = arch.outward(std::fabs(psi));
    if (psi < 0) out.x() = -out.x();
    for (const auto& s : section)
      mesh.positions.push_back(c + out * s[0] + Eigen::Vector3f(0, sign * (s[1] - 0.1f), 0));
  }
  for (int i = 0; i + 1 < samples; ++i)
    for (int k = 0; k + 1 < 5; ++k) {
      const int a = i * 5 + k, b = (i + 1) * 5 + k;
      mesh.faces.push_back(upper ? std::vector<int>{a, a + 1, b + 1, b} : std::vector<int>{a, b, b + 1, a + 1});
      mesh.faceGroups.push_back("gum");
    }
  return mesh;
}

// The tongue at rest: a flattened ellipsoid on the floor of the mouth, tip behind the lower
// incisors.
PartMesh tongue(const Arch& arch) {
  PartMesh mesh;
  mesh.name = "tongue";
  const Eigen::Vector3f centre = arch.front + Eigen::Vector3f(0, -0.75f, -2.9f);
  const Eigen::Vector3f radii(1.85f, 0.6f, 2.6f);
  const int rings = 10, segments = 16;
  for (int r = 1; r < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      const float polar = kPi * r / rings, a = 2 * kPi * k / segments;
      Eigen::Vector3f q(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar));
      if (q.y() < 0) q.y() *= 0.6f;  // a flatter underside
      mesh.positions.push_back(centre + q.cwiseProduct(radii));
    }
  const int front = int(mesh.positions.size());
  mesh.positions.push_back(centre + Eigen::Vector3f(0, 0, radii.z()));
  const int back = int(mesh.positions.size());
  mesh.positions.push_back(centre - Eigen::Vector3f(0, 0, radii.z()));
  auto ring = [&](int r, int k) { return (r - 1) * segments + (k % segments); };
  for (int k = 0; k < segments; ++k) mesh.faces.push_back({front, ring(1, k), ring(1, k + 1)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int k = 0; k < segments; ++k)
      mesh.faces.push_back({ring(r, k), ring(r + 1, k), ring(r + 1, k + 1), ring(r, k + 1)});
  for (int k = 0; k < segments; ++k) mesh.faces.push_back({ring(rings - 1, k), back, ring(rings - 1, k + 1)});
  mesh.faceGroups.assign(mesh.faces.size(), "tongue");
  return mesh;
}

// §IV-B's "upper interior" and "lower interior": the lining of the mouth, a tube from just
// behind the lip seam (its rim hugs the seam, 1.2 mm off it) over the cheeks and palate or
// floor to the pharynx, closed at the back. The upper half (palate, upper cheeks, the pharynx wall reaching
// low) stays with the skull; the lower half (floor, lower cheeks) lies just inside it and
// follows the jaw, so that the two overlap however far the jaw opens. Faces wind so that
// their front side faces into the mouth.
struct LiningSection {
  float depth, halfWidth, top, bottom;  // behind the seam's middle, and about the seam's height
};
constexpr LiningSection kLining[] = {{0.f, 2.6f, 0.12f, 0.12f}, {0.6f, 2.95f, 1.2f, 1.6f}, {1.5f, 3.0f, 1.7f, 1.95f},
                                     {3.f, 3.05f, 1.8f, 2.15f}, {4.5f, 2.85f, 1.7f, 2.5f}, {5.5f, 2.1f, 1.4f, 3.0f},
                                     {6.2f, 1.4f, 1.0f, 3.1f}};
constexpr float kLiningBackDepth = 6.8f;

PartMesh mouthLining(const std::string& name, const QuadMesh& skin, const SkinOpening& seam, bool upper) {
  const Eigen::Vector3f middle = skin.positions[seam.upper[seam.upper.size() / 2]];
  // The seam's depth across the mouth, so that the lining's front rim follows it.
  auto seamZ = [&](float x) {
    float z = middle.z(), best = 1e9f;
    for (int v : seam.upper)
      if (std::fabs(std::fabs(skin.positions[v].x()) - std::fabs(x)) < best)
        best = std::fabs(std::fabs(skin.positions[v].x()) - std::fabs(x)), z = skin.positions[v].z();
    return z;
  };
  PartMesh mesh;
  mesh.name = name;
  constexpr int kSegments = 18;
  // Each half wraps well past the sides, so that the walls still overlap at the jaw's limit.
  const float from = upper ? -1.1f : kPi - 1.1f, to = upper ? kPi + 1.1f : 2 * kPi + 1.1f;
  const float inset = upper ? 1.f : 0.95f;
  const int sections = int(std::size(kLining));
  for (int r = 0; r < sections; ++r) {
    const LiningSection& l = kLining[r];
    for (int k = 0; k <= kSegments; ++k) {
      const float psi = from + (to - from) * k / kSegments;
      const float c = std::cos(psi), s = std::sin(psi);
      const float x = inset * l.halfWidth * std::copysign(std::pow(std::fabs(c), 0.7f), c);
      const float y = middle.y() + inset * (s > 0 ? l.top : l.bottom) * std::copysign(std::pow(std::fabs(s), 0.7f), s);
      // Towards the corners, where the seam meets the cheeks, the rim tucks further back.
      const float front = seamZ(std::fabs(x) > 2.4f ? 2.4f : x) - 0.15f - 0.5f * std::pow(std::fabs(x) / 2.5f, 4.f);
      const float z = front + (middle.z() - 0.15f - l.depth - front) * smoothstep(0.f, 1.5f, l.depth);
      mesh.positions.emplace_back(x, y, z);
    }
  }
  const int back = int(mesh.positions.size());
  // The upper half's back, the pharynx wall, reaches down to the floor's depth.
  mesh.positions.emplace_back(0.f, middle.y() - (upper ? 3.f : 0.8f), middle.z() - kLiningBackDepth);
  auto at = [&](int r, int k) { return r * (kSegments + 1) + k; };
  // Seen from inside the mouth, psi runs clockwise for the upper half's rings as they go back.
  for (int r = 0; r + 1 < sections; ++r)
    for (int k = 0; k < kSegments; ++k) {
      mesh.faces.push_back({at(r, k), at(r, k + 1), at(r + 1, k + 1), at(r + 1, k)});
      mesh.faceGroups.push_back("mouth");
    }
  for (int k = 0; k < kSegments; ++k) {
    mesh.faces.push_back({at(sections - 1, k), at(sections - 1, k + 1), back});
    mesh.faceGroups.push_back("mouth");
  }
  return mesh;
}

// Appends `extra`'s vertices and faces to `part`.
void append(PartMesh& part, const PartMesh& extra) {
  const int offset = int(part.positions.size());
  part.positions.insert(part.positions.end(), extra.positions.begin(), extra.positions.end());
  for (std::vector<int> face : extra.faces) {
    for (int& v : face) v += offset;
    part.faces.push_back(face);
  }
  part.faceGroups.insert(part.faceGroups.end(), extra.faceGroups.begin(), extra.faceGroups.end());
}

}  // namespace

void placeMouthParts(const QuadMesh& skin, const SkinOpening& lipSeam, HeadParts& parts) {
  const Eigen::Vector3f seamMiddle = skin.positions[lipSeam.upper[lipSeam.upper.size() / 2]];
  const float mouthHalfWidth =
      0.5f * (skin.positions[lipSeam.upper.back()] - skin.positions[lipSeam.upper.front()]).norm();
  const Arch upperArch{seamMiddle - Eigen::Vector3f(0, 0, 0.3f), 0.98f * mouthHalfWidth, 4.4f};
  const Arch lowerArch{upperArch.front - Eigen::Vector3f(0, 0, 0.12f), 0.94f * upperArch.halfWidth, 4.3f};
  parts.upperTeeth = teeth("upper_teeth", upperArch, kUpperTeeth, true);
  parts.lowerTeeth = teeth("lower_teeth", lowerArch, kLowerTeeth, false);
  parts.upperGum = gum("upper_gum", upperArch, true);
  parts.lowerGum = gum("lower_gum", lowerArch, false);
  // The lining travels with the gums: the upper with the skull, the lower with the jaw.
  append(parts.upperGum, mouthLining("upper_gum", skin, lipSeam, true));
  append(parts.lowerGum, mouthLining("lower_gum", skin, lipSeam, false));
  parts.tongue = tongue(lowerArch);
}

}  // namespace orator::rig
