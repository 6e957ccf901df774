#pragma once
// Shirley and Chiu 1997, "A Low Distortion Map Between Disk and Square": the unit square onto
// the unit disk, keeping strata compact, so that stratified samples stay stratified (better for
// low-discrepancy samples than the polar map). Used for the lens and for cosine-weighted
// hemisphere directions.
#include <xmmintrin.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "sampling/sin_cos.h"

namespace orator::render {

inline Eigen::Vector2f concentricSampleDisk(const Eigen::Vector2f& u) {
  const float x = 2.0f * u.x() - 1.0f, y = 2.0f * u.y() - 1.0f;
  // The radius is the coordinate of larger magnitude M, the angle π/4 · m / M from its axis
  // (m the smaller magnitude); with signs restored afterwards this is Shirley and Chiu's map
  // exactly (cos is even, sin odd). The major coordinate gets the cosine, the minor one the
  // sine. Which is which is a coin flip, and a mispredicted branch costs more than the whole
  // map, so an SSE compare mask makes the choice.
  const float ax = std::abs(x), ay = std::abs(y);
  const float major = std::max(ax, ay), minor = std::min(ax, ay);
  if (major == 0) return Eigen::Vector2f::Zero();
  constexpr float kPiOver4 = 0.785398163397448309616f;
  const SinCos t = sinCosQuarterPi(kPiOver4 * (minor / major));
  const __m128 x_major = _mm_cmpgt_ss(_mm_set_ss(ax), _mm_set_ss(ay));
  const __m128 c = _mm_set_ss(t.cos), s = _mm_set_ss(t.sin);
  const float along_x = _mm_cvtss_f32(_mm_or_ps(_mm_and_ps(x_major, c), _mm_andnot_ps(x_major, s)));
  const float along_y = _mm_cvtss_f32(_mm_or_ps(_mm_and_ps(x_major, s), _mm_andnot_ps(x_major, c)));
  return {std::copysign(major * along_x, x), std::copysign(major * along_y, y)};
}

}  // namespace orator::render
