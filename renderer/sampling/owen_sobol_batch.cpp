#include "sampling/owen_sobol_batch.h"

#include <immintrin.h>

#include <cassert>

namespace orator::render {
namespace {

using Sampler = OwenSobolSampler;

__attribute__((target("avx2"))) __m256i reverseBits8(__m256i x) {
  // Bytes in reverse order within each lane, then each byte's bits by a nibble table.
  const __m256i byte_swap = _mm256_setr_epi8(3, 2, 1, 0, 7, 6, 5, 4, 11, 10, 9, 8, 15, 14, 13, 12, 3, 2, 1, 0, 7, 6, 5,
                                             4, 11, 10, 9, 8, 15, 14, 13, 12);
  const __m256i nibble_reversed =
      _mm256_setr_epi8(0x0, 0x8, 0x4, 0xC, 0x2, 0xA, 0x6, 0xE, 0x1, 0x9, 0x5, 0xD, 0x3, 0xB, 0x7, 0xF, 0x0, 0x8, 0x4,
                       0xC, 0x2, 0xA, 0x6, 0xE, 0x1, 0x9, 0x5, 0xD, 0x3, 0xB, 0x7, 0xF);
  const __m256i low_nibbles = _mm256_set1_epi8(0x0f);
  x = _mm256_shuffle_epi8(x, byte_swap);
  const __m256i low = _mm256_shuffle_epi8(nibble_reversed, _mm256_and_si256(x, low_nibbles));
  const __m256i high = _mm256_shuffle_epi8(nibble_reversed, _mm256_and_si256(_mm256_srli_epi16(x, 4), low_nibbles));
  // Each nibble result is below 16, so the 16-bit shift moves no bit into the next byte.
  return _mm256_or_si256(_mm256_slli_epi16(low, 4), high);
}

__attribute__((target("avx2"))) __m256i laineKarras8(__m256i x, std::uint32_t seed) {
  x = _mm256_add_epi32(x, _mm256_set1_epi32(int(seed)));
  for (const std::uint32_t c : {0x6c50b47cU, 0xb82f1e52U, 0xc7afe638U, 0x8d22f6e6U})
    x = _mm256_xor_si256(x, _mm256_mullo_epi32(x, _mm256_set1_epi32(int(c))));
  return x;
}

__attribute__((target("avx2"))) __m256i secondDimensionReversed8(__m256i index) {
  const auto& t = sobol_tables::kTables.second_dimension_reversed;
  const __m256i byte = _mm256_set1_epi32(0xff);
  __m256i y = _mm256_setzero_si256();
  for (int b = 0; b < 4; ++b) {
    const __m256i part = _mm256_and_si256(_mm256_srli_epi32(index, 8 * b), byte);
    y = _mm256_xor_si256(y, _mm256_i32gather_epi32(reinterpret_cast<const int*>(t[size_t(b)].data()), part, 4));
  }
  return y;
}

// unitFloatOfReversed: the top 24 bits of the reversal, exactly, as a float in [0, 1).
__attribute__((target("avx2"))) __m256 unitFloatOfReversed8(__m256i bits) {
  return _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_srli_epi32(reverseBits8(bits), 8)),
                       _mm256_set1_ps(1.0f / 16777216.0f));
}

__attribute__((target("avx2"))) void points8(const OwenSobolPixel& pixel, std::uint32_t pair, std::uint32_t first,
                                             int count, Eigen::Vector2f* points) {
  const std::uint32_t seed = pixel.pairSeed(pair);
  const __m256i index = _mm256_add_epi32(_mm256_set1_epi32(int(first)), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  const __m256i shuffled = reverseBits8(laineKarras8(reverseBits8(index), seed));
  const __m256 x = unitFloatOfReversed8(laineKarras8(shuffled, seed + Sampler::kXSeedOffset));
  const __m256 y = unitFloatOfReversed8(laineKarras8(secondDimensionReversed8(shuffled), seed + Sampler::kYSeedOffset));
  alignas(32) float xs[8], ys[8];
  _mm256_store_ps(xs, x);
  _mm256_store_ps(ys, y);
  for (int k = 0; k < count; ++k) points[k] = {xs[k], ys[k]};
}

}  // namespace

void owenSobolPoints(const OwenSobolPixel& pixel, std::uint32_t pair, std::uint32_t first, int count,
                     Eigen::Vector2f* points) {
  assert(count >= 0 && count <= 8);
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) return points8(pixel, pair, first, count, points);
  for (int k = 0; k < count; ++k) points[k] = Sampler(pixel, first + std::uint32_t(k)).point(pair);
}

}  // namespace orator::render
