#include "scan/mesh_scanning.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace orator::rig {
namespace {

constexpr float kPi = 3.14159265358979323846f;

// A standard normal deviate from the sample's index alone (Box–Muller on two hashed
// uniforms), so the noise is the same on every machine and in any scan order.
float gaussianNoise(std::uint64_t seed, std::uint64_t sample) {
  const auto mix = [](std::uint64_t z) {  // splitmix64's finaliser
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  const std::uint64_t a = mix(seed * 0x9e3779b97f4a7c15ULL + 2 * sample + 1), b = mix(a + 0x632be59bd9b4e019ULL);
  const double u1 = (double(a >> 11) + 0.5) / 9007199254740992.0, u2 = double(b >> 11) / 9007199254740992.0;
  return float(std::sqrt(-2 * std::log(u1)) * std::cos(2 * 3.14159265358979323846 * u2));
}

struct SampleHit {
  float radius = -1;  // < 0: nothing hit yet
  bool grazing = false;
  Eigen::Vector3f color = Eigen::Vector3f::Zero();
};

// The column range a triangle covers, its angles unwrapped around the first corner's so a
// triangle across the back seam (θ = ±π) is one interval.
void angularExtent(const std::array<Eigen::Vector3f, 3>& p, float& lo, float& hi) {
  const float a0 = std::atan2(p[0].x(), p[0].z());
  lo = hi = a0;
  for (int k = 1; k < 3; ++k) {
    float a = std::atan2(p[k].x(), p[k].z());
    if (a - a0 > kPi) a -= 2 * kPi;
    if (a0 - a > kPi) a += 2 * kPi;
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
}

}  // namespace

CylindricalScan scanTriangles(const ScannedTriangles& mesh, const ScannerSettings& settings) {
  CylindricalScan scan;
  scan.columns = settings.columns;
  scan.rows = settings.rows;
  scan.yTop = settings.yTop;
  scan.yBottom = settings.yBottom;
  std::vector<SampleHit> hits(std::size_t(scan.rows) * std::size_t(scan.columns));
  const float cosGrazing = std::cos(settings.maxGrazingAngleDegrees * kPi / 180);

  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::array<Eigen::Vector3f, 3> p = {mesh.positions[std::size_t(mesh.triangles[t][0])],
                                              mesh.positions[std::size_t(mesh.triangles[t][1])],
                                              mesh.positions[std::size_t(mesh.triangles[t][2])]};
    float thetaLo, thetaHi;
    angularExtent(p, thetaLo, thetaHi);
    // A triangle around the axis itself subtends a large angle; the scanner cannot see it.
    if (thetaHi - thetaLo > kPi / 2) continue;
    const float yLo = std::min({p[0].y(), p[1].y(), p[2].y()}), yHi = std::max({p[0].y(), p[1].y(), p[2].y()});
    const int rowBegin = std::max(0, int(std::ceil(scan.rowOf(yHi)))),
              rowEnd = std::min(scan.rows - 1, int(std::floor(scan.rowOf(yLo))));
    const int columnBegin = int(std::ceil(scan.columnOf(thetaLo))), columnEnd = int(std::floor(scan.columnOf(thetaHi)));
    const Eigen::Vector3f e1 = p[1] - p[0], e2 = p[2] - p[0];
    const Eigen::Vector3f normal = e1.cross(e2).normalized();
    for (int row = rowBegin; row <= rowEnd; ++row) {
      const Eigen::Vector3f origin(0, scan.y(float(row)), 0);
      for (int column = columnBegin; column <= columnEnd; ++column) {
        const float angle = scan.theta(float(column));
        const Eigen::Vector3f direction(std::sin(angle), 0, std::cos(angle));
        // Möller–Trumbore.
        const Eigen::Vector3f pv = direction.cross(e2);
        const float det = e1.dot(pv);
        if (std::abs(det) < 1e-12f) continue;
        const Eigen::Vector3f tv = origin - p[0];
        const float u = tv.dot(pv) / det;
        if (u < 0 || u > 1) continue;
        const Eigen::Vector3f qv = tv.cross(e1);
        const float v = direction.dot(qv) / det;
        if (v < 0 || u + v > 1) continue;
        const float distance = e2.dot(qv) / det;
        const int wrapped = ((column % scan.columns) + scan.columns) % scan.columns;
        SampleHit& hit = hits[std::size_t(row) * std::size_t(scan.columns) + std::size_t(wrapped)];
        if (distance <= hit.radius) continue;
        hit.radius = distance;
        hit.grazing = std::abs(normal.dot(direction)) < cosGrazing;
        const auto& c = mesh.cornerColors[t];
        hit.color = (1 - u - v) * c[0] + u * c[1] + v * c[2];
      }
    }
  }

  scan.radius.resize(hits.size());
  scan.color.resize(hits.size());
  for (std::size_t s = 0; s < hits.size(); ++s) {
    const bool seen = hits[s].radius > 0 && !hits[s].grazing;
    scan.radius[s] = seen ? hits[s].radius + settings.rangeNoise * gaussianNoise(settings.noiseSeed, s)
                          : std::numeric_limits<float>::quiet_NaN();
    scan.color[s] = seen ? hits[s].color : Eigen::Vector3f::Zero();
  }
  return scan;
}

}  // namespace orator::rig
