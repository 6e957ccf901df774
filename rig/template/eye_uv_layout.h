// The eyeballs' texture layout (docs/head-template.md, "UVs"): a polar disc centred on the
// optical axis, so that the iris and pupil sit in one seamless disc in the middle of the map
// and only the hidden back pole is cut. With polar angle θ from the axis (0 at the pupil's
// centre, π at the back pole) and azimuth φ about it (0 towards the eye's temple, π/2 up):
//   u = ½ + ½ (θ / π) cos φ,   v = ½ + ½ (θ / π) sin φ.
// Both eyes use one map: φ = 0 points to the temple of either eye (+X for the left eye, −X for
// the right), so the medial canthus is at u < ½ on both and the right eye's layout is the
// left's mirror image.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace orator::rig {

// Where the pupil and the iris end, as polar angles on the globe (eye_parts.cpp).
inline constexpr float kPupilPolarAngle = 0.15f, kIrisPolarAngle = 0.55f;

inline Eigen::Vector2f eyeUv(float polar, float azimuth) {
  constexpr float kPi = 3.14159265358979f;
  const float r = 0.5f * polar / kPi;
  return {0.5f + r * std::cos(azimuth), 0.5f + r * std::sin(azimuth)};
}

struct EyeDirection {
  float polar = 0, azimuth = 0;  // θ, φ as above
};

// The inverse of eyeUv; points outside the disc (r > ½) get polar angles beyond π.
inline EyeDirection eyeDirectionAt(const Eigen::Vector2f& uv) {
  constexpr float kPi = 3.14159265358979f;
  const Eigen::Vector2f d = uv - Eigen::Vector2f(0.5f, 0.5f);
  return {2 * kPi * d.norm(), std::atan2(d.y(), d.x())};
}

}  // namespace orator::rig
