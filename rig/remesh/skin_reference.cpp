#include "remesh/skin_reference.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace orator::rig {

std::optional<SkinReference> measureSkin(const UnrolledFrame& frame, const ScanChannel& luminance,
                                         const ScanChannel& redness, const Eigen::Vector2f& noseTip) {
  std::vector<float> l, q;
  const Eigen::Vector2f a = frame.toGrid(noseTip + Eigen::Vector2f(-4.5f, 1.5f)),
                        b = frame.toGrid(noseTip + Eigen::Vector2f(4.5f, -1.5f));
  for (int r = std::max(int(a.x()), 0); r <= std::min(int(b.x()), luminance.rows - 1); ++r)
    for (int c = int(a.y()); c <= int(b.y()); ++c) {
      const int cw = (c % luminance.columns + luminance.columns) % luminance.columns;
      const float across = std::fabs(frame.toPlane(float(r), float(cw)).x() - noseTip.x());
      if (across < 2.f || !std::isfinite(luminance.at(r, cw))) continue;
      l.push_back(luminance.at(r, cw));
      q.push_back(redness.at(r, cw));
    }
  if (l.size() < 20) return std::nullopt;
  const auto median = [](std::vector<float>& v) {
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  return SkinReference{median(l), median(q)};
}

}  // namespace orator::rig
