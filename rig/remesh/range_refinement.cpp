#include "remesh/range_refinement.h"

#include "remesh/cylindrical_projection.h"

#include <cmath>

namespace orator::rig {
namespace {

constexpr int kRounds = 8;
constexpr float kMaxRadialStepCm = 1.5f;  // farther off, the ray is not seeing the same part

}  // namespace

RoughAlignment refineOnRange(const CylindricalScan& scan, const std::vector<Eigen::Vector3f>& templatePoints,
                             const std::vector<char>& usable, const std::vector<PointMatch>& features,
                             const RoughAlignment& start, const std::optional<FaceBandMatch>& bands,
                             float surfaceShare) {
  RoughAlignment a = start;
  for (int round = 0; round < kRounds; ++round) {
    std::vector<PointMatch> matches = features;
    for (size_t v = 0; v < templatePoints.size(); ++v) {
      if (!usable[v]) continue;
      const Eigen::Vector3f at = a.apply(templatePoints[v]);
      const std::optional<Eigen::Vector3f> onScan = pointOnScannerRay(scan, at, kMaxRadialStepCm);
      if (!onScan) continue;
      const std::optional<Eigen::Vector3f> normal = scanNormalAt(scan, std::atan2(at.x(), at.z()), at.y());
      if (normal) matches.push_back({templatePoints[v], at + (*onScan - at).dot(*normal) * *normal, 1});
    }
    const size_t surfaceCount = matches.size() - features.size();
    if (surfaceCount == 0) break;
    const float weight = surfaceShare * float(features.size()) / float(surfaceCount);
    for (size_t i = features.size(); i < matches.size(); ++i) matches[i].weight = weight;
    a = bands ? fitRoughAlignment(matches, bands->templateBands, bands->scanBands) : fitGlobalTransform(matches, a);
  }
  return a;
}

}  // namespace orator::rig
