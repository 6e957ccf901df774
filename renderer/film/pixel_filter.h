#pragma once
// Pixel reconstruction by filter importance sampling (Ernst et al. 2006, "Filter Importance
// Sampling"; as in pbrt-v4): each camera sample is placed with the filter's distribution around
// its pixel centre and counts with weight one. A sample then touches only its own pixel, which
// keeps pixels independent (and renders deterministic) at the price of slightly more noise
// than splatting.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <string>

namespace orator::render {

enum class PixelFilterType { Box, Gaussian };

class PixelFilter {
 public:
  // Box: one pixel wide. Gaussian: standard deviation 0.5 px, truncated at radius 1.5 px.
  explicit PixelFilter(PixelFilterType type = PixelFilterType::Gaussian);

  // Offset from the pixel centre, in pixels, for a uniform 2D sample.
  Eigen::Vector2f sampleOffset(const Eigen::Vector2f& u) const { return {sample1D(u.x()), sample1D(u.y())}; }
  // One offset coordinate for each of eight uniform values, as sampleOffset gives it, bit for
  // bit: a camera batch's in AVX2 lanes where the CPU has them.
  void sampleOffsets8(const float* u, float* offsets) const;
  float radius() const { return radius_; }

 private:
  // Inline: two calls per camera sample.
  float sample1D(float u) const {
    if (type_ == PixelFilterType::Box) return u - 0.5f;
    const float position = u * kTableSize;
    const int i = std::min(int(position), kTableSize - 1);
    const float t = position - float(i);
    return inverse_cdf_[i] + t * (inverse_cdf_[i + 1] - inverse_cdf_[i]);
  }

  static constexpr int kTableSize = 256;
  PixelFilterType type_;
  float radius_;
  std::array<float, kTableSize + 1> inverse_cdf_{};  // Gaussian: offsets at evenly spaced CDF values
};

}  // namespace orator::render
