#include "film/pixel_filter.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>

namespace orator::render {

namespace {
constexpr float kGaussianSigma = 0.5f;
constexpr float kGaussianRadius = 1.5f;

// sample1D's table interpolation in eight lanes: the same operations in the same order.
__attribute__((target("avx2"))) void interpolate8(const float* table, int table_size, const float* u, float* out) {
  const __m256 position = _mm256_mul_ps(_mm256_loadu_ps(u), _mm256_set1_ps(float(table_size)));
  const __m256i i = _mm256_min_epi32(_mm256_cvttps_epi32(position), _mm256_set1_epi32(table_size - 1));
  const __m256 t = _mm256_sub_ps(position, _mm256_cvtepi32_ps(i));
  const __m256 a = _mm256_i32gather_ps(table, i, 4);
  const __m256 b = _mm256_i32gather_ps(table + 1, i, 4);
  _mm256_storeu_ps(out, _mm256_add_ps(a, _mm256_mul_ps(t, _mm256_sub_ps(b, a))));
}
}  // namespace

void PixelFilter::sampleOffsets8(const float* u, float* offsets) const {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (type_ == PixelFilterType::Gaussian && avx2) return interpolate8(inverse_cdf_.data(), kTableSize, u, offsets);
  for (int k = 0; k < 8; ++k) offsets[k] = sample1D(u[k]);
}

PixelFilter::PixelFilter(PixelFilterType type)
    : type_(type), radius_(type == PixelFilterType::Box ? 0.5f : kGaussianRadius) {
  if (type_ != PixelFilterType::Gaussian) return;
  // Tabulate the truncated Gaussian's CDF finely, then invert it at evenly spaced levels.
  constexpr int kSteps = 4096;
  std::array<double, kSteps + 1> cdf{};
  for (int i = 1; i <= kSteps; ++i) {
    const double x = -kGaussianRadius + 2.0 * kGaussianRadius * (i - 0.5) / kSteps;
    cdf[i] = cdf[i - 1] + std::exp(-x * x / (2.0 * kGaussianSigma * kGaussianSigma));
  }
  for (double& c : cdf) c /= cdf[kSteps];
  int j = 0;
  for (int k = 0; k <= kTableSize; ++k) {
    const double level = double(k) / kTableSize;
    while (j < kSteps && cdf[j + 1] < level) ++j;
    const double span = cdf[j + 1] - cdf[j];
    const double t = span > 0 ? (level - cdf[j]) / span : 0.0;
    inverse_cdf_[k] = float(-kGaussianRadius + 2.0 * kGaussianRadius * (j + std::clamp(t, 0.0, 1.0)) / kSteps);
  }
}

}  // namespace orator::render
