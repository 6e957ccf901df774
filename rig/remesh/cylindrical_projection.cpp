#include "remesh/cylindrical_projection.h"

#include "remesh/offset_extension.h"

#include <Eigen/Geometry>
#include <cmath>

namespace orator::rig {
namespace {

// Where the ray meets the surface at a grazing angle (the top of the head) it slides a vertex a
// long way along the surface for a small error across it; within 70° of the normal the slide
// is under three times the vertex's distance from the surface.
constexpr float kMinimumRayCosine = 0.34f;

}  // namespace

std::optional<Eigen::Vector3f> pointOnScannerRay(const CylindricalScan& scan, const Eigen::Vector3f& q,
                                                 float maxRadialStep) {
  const float radius = std::hypot(q.x(), q.z());
  if (radius < 1e-6f) return std::nullopt;
  const std::optional<float> scanned = scan.interpolatedRadius(std::atan2(q.x(), q.z()), q.y());
  if (!scanned || std::fabs(*scanned - radius) > maxRadialStep) return std::nullopt;
  return Eigen::Vector3f(q.x() * (*scanned / radius), q.y(), q.z() * (*scanned / radius));
}

std::optional<Eigen::Vector3f> scanNormalAt(const CylindricalScan& scan, float theta, float y) {
  const float dTheta = 6.2831853f / float(scan.columns), dy = (scan.yTop - scan.yBottom) / float(scan.rows);
  const auto point = [&](float t, float h) -> std::optional<Eigen::Vector3f> {
    const std::optional<float> r = scan.interpolatedRadius(t, h);
    if (!r) return std::nullopt;
    return Eigen::Vector3f(*r * std::sin(t), h, *r * std::cos(t));
  };
  const auto west = point(theta - dTheta, y), east = point(theta + dTheta, y), up = point(theta, y + dy),
             down = point(theta, y - dy);
  if (!west || !east || !up || !down) return std::nullopt;
  Eigen::Vector3f n = (*east - *west).cross(*up - *down);
  if (n.norm() < 1e-9f) return std::nullopt;
  n.normalize();
  return n.dot(Eigen::Vector3f(std::sin(theta), 0, std::cos(theta))) < 0 ? Eigen::Vector3f(-n) : n;
}

CylindricalProjection projectOntoScan(const CylindricalScan& scan, const QuadMesh& topology,
                                      const std::vector<Eigen::Vector3f>& weldPositions,
                                      const std::vector<Eigen::Vector3f>& deformed,
                                      const std::vector<char>& projectable, float maxRadialStep) {
  const CoincidentGroups groups = coincidentGroups(weldPositions);
  // One outward normal per group of the deformed skin (area-weighted, from the quads'
  // diagonals), so the copies of a seam vertex move alike.
  std::vector<Eigen::Vector3f> groupNormal(size_t(groups.groupCount), Eigen::Vector3f::Zero());
  for (const std::array<int, 4>& q : topology.faces) {
    const Eigen::Vector3f n =
        (deformed[size_t(q[2])] - deformed[size_t(q[0])]).cross(deformed[size_t(q[3])] - deformed[size_t(q[1])]);
    for (int v : q) groupNormal[size_t(groups.group[size_t(v)])] += n;
  }
  for (Eigen::Vector3f& n : groupNormal)
    n = n.norm() > 1e-12f ? Eigen::Vector3f(n.normalized()) : Eigen::Vector3f::Zero();
  const auto normalOf = [&](size_t v) -> const Eigen::Vector3f& { return groupNormal[size_t(groups.group[v])]; };

  CylindricalProjection result;
  result.projected.assign(deformed.size(), 0);
  result.positions = deformed;
  std::vector<Eigen::Vector3f> normalStep(deformed.size(), Eigen::Vector3f::Zero());
  for (size_t v = 0; v < deformed.size(); ++v) {
    if (!projectable[v]) continue;
    const std::optional<Eigen::Vector3f> onScan = pointOnScannerRay(scan, deformed[v], maxRadialStep);
    if (!onScan) continue;
    const Eigen::Vector3f ray = Eigen::Vector3f(onScan->x(), 0, onScan->z()).normalized();
    const std::optional<Eigen::Vector3f> normal = scanNormalAt(scan, std::atan2(onScan->x(), onScan->z()), onScan->y());
    if (!normal || normal->dot(ray) < kMinimumRayCosine) continue;
    result.positions[v] = *onScan;
    normalStep[v].x() = (*onScan - deformed[v]).dot(normalOf(v));
    result.projected[v] = 1;
  }
  const std::vector<Eigen::Vector3f> smooth = extendOffsetsHarmonically(topology, groups, normalStep, result.projected);
  for (size_t v = 0; v < deformed.size(); ++v)
    if (!result.projected[v]) result.positions[v] = deformed[v] + smooth[v].x() * normalOf(v);
  return result;
}

}  // namespace orator::rig
