#include "synthetic/solid_noise.h"

#include <cmath>

namespace orator::rig {
namespace {

std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

float unit(std::uint64_t h) { return float(h >> 40) * 0x1.0p-24f; }  // [0, 1), 24 bits

float fade(float t) { return t * t * t * (t * (t * 6 - 15) + 10); }

}  // namespace

std::uint64_t SolidNoise::hash(std::int64_t x, std::int64_t y, std::int64_t z, std::uint64_t salt) const {
  // One finaliser over the cell's coordinates, each spread by a large odd constant: enough
  // mixing for a texture, and the noise's cost is mostly this hash.
  return mix(seed_ ^ salt ^ std::uint64_t(x) * 0x9E3779B97F4A7C15ull ^ std::uint64_t(y) * 0xC2B2AE3D27D4EB4Full ^
             std::uint64_t(z) * 0x165667B19E3779F9ull);
}

float SolidNoise::latticeValue(std::int64_t x, std::int64_t y, std::int64_t z) const {
  return 2 * unit(hash(x, y, z, 0x76616C7565ull)) - 1;
}

float SolidNoise::value(const Eigen::Vector3f& p) const {
  const float fx = std::floor(p.x()), fy = std::floor(p.y()), fz = std::floor(p.z());
  const auto x = std::int64_t(fx), y = std::int64_t(fy), z = std::int64_t(fz);
  const float tx = fade(p.x() - fx), ty = fade(p.y() - fy), tz = fade(p.z() - fz);
  auto lerp = [](float a, float b, float t) { return a + t * (b - a); };
  float planes[2];
  for (int k = 0; k < 2; ++k) {
    const float a = lerp(latticeValue(x, y, z + k), latticeValue(x + 1, y, z + k), tx);
    const float b = lerp(latticeValue(x, y + 1, z + k), latticeValue(x + 1, y + 1, z + k), tx);
    planes[k] = lerp(a, b, ty);
  }
  return lerp(planes[0], planes[1], tz);
}

float SolidNoise::fractal(const Eigen::Vector3f& p, int octaves) const {
  float sum = 0, amplitude = 1, total = 0;
  Eigen::Vector3f q = p;
  for (int i = 0; i < octaves; ++i) {
    // Each octave shifted, so that the lattices' origins do not line up into a visible seam.
    sum += amplitude * value(q + Eigen::Vector3f(17.3f, 5.9f, 31.1f) * float(i));
    total += amplitude;
    amplitude *= 0.5f;
    q *= 2.f;
  }
  return sum / total;
}

SolidNoise::Cell SolidNoise::cellular(const Eigen::Vector3f& p, float within) const {
  const Eigen::Vector3f base(std::floor(p.x()), std::floor(p.y()), std::floor(p.z()));
  const Eigen::Vector3f inCell = p - base;
  const auto x = std::int64_t(base.x()), y = std::int64_t(base.y()), z = std::int64_t(base.z());
  Cell nearest{within * within, 0};
  // The distance from p to a neighbouring cell, per axis: 0 for its own column, else to the
  // shared face.
  auto gap = [](int d, float t) { return d < 0 ? t : d > 0 ? 1 - t : 0.f; };
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const float gx = gap(dx, inCell.x()), gy = gap(dy, inCell.y()), gz = gap(dz, inCell.z());
        if (gx * gx + gy * gy + gz * gz >= nearest.distance) continue;
        const std::int64_t cx = x + dx, cy = y + dy, cz = z + dz;
        const std::uint64_t h = hash(cx, cy, cz, 0x63656C6Cull);
        const Eigen::Vector3f feature(float(cx) + unit(h), float(cy) + unit(mix(h + 1)), float(cz) + unit(mix(h + 2)));
        const float d = (feature - p).squaredNorm();
        if (d < nearest.distance) nearest = {d, unit(mix(h + 3))};
      }
  nearest.distance = std::sqrt(nearest.distance);
  return nearest;
}

}  // namespace orator::rig
