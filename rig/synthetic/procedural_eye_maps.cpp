#include "synthetic/procedural_eye_maps.h"

#include "synthetic/solid_noise.h"
#include "template/eye_uv_layout.h"

#include <algorithm>
#include <cmath>

namespace orator::rig {
namespace {

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.f, 1.f);
  return t * t * (3 - 2 * t);
}

template <class Texel>
TextureImage eyeMap(int size, const Texel& texel) {
  TextureImage map;
  map.width = map.height = size;
  map.texels.resize(std::size_t(size) * std::size_t(size));
  for (int r = 0; r < size; ++r)
    for (int c = 0; c < size; ++c) {
      const Eigen::Vector2f uv((float(c) + 0.5f) / float(size), 1 - (float(r) + 0.5f) / float(size));
      map.at(r, c) = texel(eyeDirectionAt(uv));
    }
  return map;
}

}  // namespace

TextureImage irisMap(const Eigen::Vector3f& irisColor, int size, std::uint64_t seed) {
  const SolidNoise noise(seed);
  // The iris is flat (eye_parts.cpp): ρ, the radius on its plane over the iris's radius.
  const float pupil = std::sin(kPupilPolarAngle) / std::sin(kIrisPolarAngle);
  constexpr float kLimbus = 0.35f;  // the limbal ring's shade of the iris colour
  return eyeMap(size, [&](const EyeDirection& d) -> Eigen::Vector3f {
    if (d.polar >= kIrisPolarAngle) return irisColor * kLimbus;
    const float rho = std::sin(d.polar) / std::sin(kIrisPolarAngle);
    if (rho < pupil) return Eigen::Vector3f::Constant(0.01f);
    const float cs = std::cos(d.azimuth), sn = std::sin(d.azimuth);
    // Noise on a cylinder about the axis, so that it is periodic in azimuth.
    auto around = [&](float radius, float along, const Eigen::Vector3f& shift) -> Eigen::Vector3f {
      return Eigen::Vector3f(radius * cs, radius * sn, along) + shift;
    };
    const float collarette = 0.47f + 0.035f * noise.value(around(3.f, 0, Eigen::Vector3f(5, 5, 5)));
    const float fibres = noise.fractal(around(40.f, 4.f * rho, Eigen::Vector3f::Zero()), 3);
    const SolidNoise::Cell crypt = noise.cellular(around(5.f, 6.f * rho, Eigen::Vector3f(13, 7, 3)));
    const float crypts = smoothstep(0.5f, 0.15f, crypt.distance) * (crypt.random > 0.5f ? 1.f : 0.f) *
                         smoothstep(collarette, collarette + 0.05f, rho) * smoothstep(0.85f, 0.7f, rho);
    float shade = 1 + 0.25f * fibres;
    shade *= 1 + 0.35f * smoothstep(0.04f, 0.f, std::abs(rho - collarette));  // the collarette's ridge
    shade *= 0.85f + 0.15f * smoothstep(pupil, collarette, rho);              // the pupillary zone
    shade *= 1 - 0.6f * smoothstep(pupil + 0.04f, pupil, rho);                // the pigment ruff
    shade *= 1 - 0.45f * crypts;
    shade *= 1 - (1 - kLimbus) * smoothstep(0.86f, 0.99f, rho);  // the limbal ring
    return (irisColor * shade).cwiseMax(0.005f).cwiseMin(0.9f);
  });
}

TextureImage scleraMap(int size, std::uint64_t seed) {
  const SolidNoise noise(seed);
  const Eigen::Vector3f white(0.78f, 0.75f, 0.70f), canthus(0.80f, 0.64f, 0.56f), vein(0.55f, 0.10f, 0.09f);
  constexpr float kPi = 3.14159265358979f;
  return eyeMap(size, [&](const EyeDirection& d) -> Eigen::Vector3f {
    const float polar = std::min(d.polar, kPi);
    const Eigen::Vector3f onGlobe(std::sin(polar) * std::cos(d.azimuth), std::sin(polar) * std::sin(d.azimuth),
                                  std::cos(polar));
    // The corners: along the lid opening, away from the limbus.
    const float horizontal = std::pow(std::abs(std::cos(d.azimuth)), 3.f);
    const float corner = horizontal * smoothstep(kIrisPolarAngle + 0.1f, 1.6f, polar);
    Eigen::Vector3f c = white + 0.6f * corner * (canthus - white);
    c *= 1 + 0.03f * noise.fractal(4.f * onGlobe, 3);
    // Veins: where a noise crosses zero. One family stretched across the azimuth, so that its
    // vessels run from the corners towards the limbus, and a finer one for their branches.
    const Eigen::Vector3f around(std::cos(d.azimuth), std::sin(d.azimuth), 0);
    const float trunks = std::abs(noise.fractal(9.f * around + Eigen::Vector3f(0, 0, 2.5f * polar + 19.f), 3));
    const float branches = std::abs(noise.fractal(7.f * onGlobe + Eigen::Vector3f(38, 6, 22), 3));
    const float veins = std::max(smoothstep(0.04f * (0.4f + corner), 0.f, trunks),
                                 0.6f * smoothstep(0.02f * (0.4f + corner), 0.f, branches));
    const float density = smoothstep(kIrisPolarAngle, kIrisPolarAngle + 0.3f, polar) * (0.15f + 0.85f * corner);
    return c + std::min(1.f, veins * density) * (vein - c);
  });
}

}  // namespace orator::rig
