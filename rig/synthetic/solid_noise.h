// Solid (3D) noise for the procedural textures: lattice value noise with quintic fade (Perlin
// 2002's interpolant), its fractal sum, and cellular noise (Worley 1996, one feature point per
// unit cell). Evaluated at points of the surface in cm, so a texture made from it has no seams
// where its UV charts are cut. The lattice is hashed with SplitMix64's finaliser from the seed
// and the cell: integer arithmetic, the same values on every machine and in any order.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace orator::rig {

class SolidNoise {
 public:
  explicit SolidNoise(std::uint64_t seed) : seed_(seed) {}

  // In [−1, 1], smooth, features about one unit across.
  float value(const Eigen::Vector3f& p) const;
  // Σ 2^−i value(2^i p) over `octaves`, normalised back to [−1, 1].
  float fractal(const Eigen::Vector3f& p, int octaves) const;

  struct Cell {
    float distance = 0;  // to the nearest feature point, in lattice units
    float random = 0;    // [0, 1), that feature point's own number
  };
  // Only feature points nearer than `within` are looked for (cells farther than that are
  // skipped, which is what makes small pores cheap); if there is none, distance is `within`
  // and random 0.
  Cell cellular(const Eigen::Vector3f& p, float within = 1.5f) const;

 private:
  std::uint64_t hash(std::int64_t x, std::int64_t y, std::int64_t z, std::uint64_t salt) const;
  float latticeValue(std::int64_t x, std::int64_t y, std::int64_t z) const;

  std::uint64_t seed_;
};

}  // namespace orator::rig
