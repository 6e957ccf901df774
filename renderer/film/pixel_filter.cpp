#include "film/pixel_filter.h"

#include <algorithm>
#include <cmath>

namespace orator::render {

namespace {
constexpr float kGaussianSigma = 0.5f;
constexpr float kGaussianRadius = 1.5f;
}  // namespace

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
