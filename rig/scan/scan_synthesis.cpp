#include "scan/scan_synthesis.h"

#include "face/part_placement.h"
#include "scan/synthetic_skin_texture.h"

#include <cmath>

namespace orator::rig {
namespace {

constexpr float kPi = 3.14159265358979323846f;

// A uniform number in [−1, 1) from (seed, index): the same on every machine.
float signedUniform(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed * 0x9e3779b97f4a7c15ULL + index * 0xd1b54a32d192ed03ULL + 1;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return float(double(z >> 11) / 4503599627370496.0 - 1.0);
}

void addSkin(const QuadMesh& skin, const std::vector<Eigen::Vector3f>& vertexColors, ScannedTriangles& out) {
  const int base = int(out.positions.size());
  out.positions.insert(out.positions.end(), skin.positions.begin(), skin.positions.end());
  for (const std::array<int, 4>& quad : skin.faces)
    for (const std::array<int, 3> corners : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
      std::array<int, 3> triangle;
      std::array<Eigen::Vector3f, 3> colors;
      for (int k = 0; k < 3; ++k) {
        triangle[k] = base + quad[corners[k]];
        colors[k] = vertexColors[std::size_t(quad[corners[k]])];
      }
      out.triangles.push_back(triangle);
      out.cornerColors.push_back(colors);
    }
}

// The eyeball as the scanner sees it: sclera, iris and pupil (the cornea is clear).
void addEyeball(const PartMesh& eyeball, const SkinTexture& texture, ScannedTriangles& out) {
  const int base = int(out.positions.size());
  out.positions.insert(out.positions.end(), eyeball.positions.begin(), eyeball.positions.end());
  for (std::size_t f = 0; f < eyeball.faces.size(); ++f) {
    const std::vector<int>& face = eyeball.faces[f];
    const Eigen::Vector3f color = texture.eyeColor(eyeball.faceGroups[f]);
    for (std::size_t k = 1; k + 1 < face.size(); ++k) {
      out.triangles.push_back({base + face[0], base + face[k], base + face[k + 1]});
      out.cornerColors.push_back({color, color, color});
    }
  }
}

}  // namespace

ScanPose randomScanPose(std::uint64_t seed) {
  const float yaw = 6 * kPi / 180 * signedUniform(seed, 0), pitch = 4 * kPi / 180 * signedUniform(seed, 1),
              roll = 4 * kPi / 180 * signedUniform(seed, 2);
  ScanPose pose;
  pose.rotation = (Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitY()) * Eigen::AngleAxisf(pitch, Eigen::Vector3f::UnitX()) *
                   Eigen::AngleAxisf(roll, Eigen::Vector3f::UnitZ()))
                      .toRotationMatrix();
  pose.translation = Eigen::Vector3f(signedUniform(seed, 3), signedUniform(seed, 4), signedUniform(seed, 5));
  return pose;
}

SyntheticScan scanSyntheticPerson(const SyntheticPerson& person, const HeadTemplate& head, const ScanPose& pose,
                                  const ScannerSettings& settings) {
  const HeadParts parts = placePartsOnSkin(head, person.skin.positions);
  const SkinTexture texture = syntheticSkinTexture(person);

  SyntheticScan result;
  result.pose = pose;
  QuadMesh posedSkin = person.skin;
  for (Eigen::Vector3f& p : posedSkin.positions) p = pose.apply(p);
  result.truthSkin = posedSkin.positions;
  for (const auto& [name, vertex] : head.featurePoints) result.truthFeatures[name] = result.truthSkin[std::size_t(vertex)];
  result.truthFeatures["3.5"] = pose.apply(parts.leftPupil);
  result.truthFeatures["3.6"] = pose.apply(parts.rightPupil);

  ScannedTriangles scanned;
  addSkin(posedSkin, texture.vertexColors(head, person.id), scanned);
  for (const PartMesh* eyeball : {&parts.leftEyeball, &parts.rightEyeball}) {
    PartMesh posed = *eyeball;
    for (Eigen::Vector3f& p : posed.positions) p = pose.apply(p);
    addEyeball(posed, texture, scanned);
  }
  ScannerSettings personal = settings;
  personal.noiseSeed = settings.noiseSeed * 1000003ULL + std::uint64_t(person.id);
  result.scan = scanTriangles(scanned, personal);
  return result;
}

}  // namespace orator::rig
