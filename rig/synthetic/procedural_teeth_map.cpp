#include "synthetic/procedural_teeth_map.h"

#include "synthetic/solid_noise.h"

#include <algorithm>
#include <cmath>

namespace orator::rig {
namespace {

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.f, 1.f);
  return t * t * (3 - 2 * t);
}

}  // namespace

TextureImage teethMap(int width, int height, std::uint64_t seed) {
  const SolidNoise noise(seed);
  const Eigen::Vector3f enamel(0.80f, 0.76f, 0.66f), cervical(0.76f, 0.66f, 0.48f), incisal(0.58f, 0.61f, 0.64f);
  TextureImage map;
  map.width = width;
  map.height = height;
  map.texels.resize(std::size_t(width) * std::size_t(height));
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const float u = (float(c) + 0.5f) / float(width), v = 1 - (float(r) + 0.5f) / float(height);
      const int tooth = std::min(15, int(u * 16));
      // 0 for the central incisors, 1 for the canines, beyond for the back teeth.
      const float fromMidline = std::abs(float(tooth) - 7.5f) - 0.5f;
      const float front = smoothstep(2.5f, 1.5f, fromMidline);
      Eigen::Vector3f c0 = enamel + smoothstep(0.35f, 0.f, v) * (cervical - enamel);
      c0 += front * smoothstep(0.8f, 0.97f, v) * (incisal - c0);
      const float perTooth = noise.value(Eigen::Vector3f(float(tooth) * 1.37f, 0.5f, 0.5f));
      const float lines = noise.value(Eigen::Vector3f(float(tooth) * 3.1f, 40.f * v, 2.f * u));
      c0 *= 1 + 0.04f * perTooth + 0.015f * lines;
      map.at(r, c) = c0.cwiseMax(0.02f).cwiseMin(0.9f);
    }
  return map;
}

}  // namespace orator::rig
