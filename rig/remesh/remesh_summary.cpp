#include "remesh/remesh_summary.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

namespace orator::rig {

std::string formatRemeshSummary(const RemeshResult& result) {
  char line[256];
  std::string text = "features:\n";
  for (const auto& [name, f] : result.features) {
    std::snprintf(line, sizeof line, "  %-5s %-10s (%6.2f, %6.2f, %6.2f) cm  confidence %.2f  %s\n", name.c_str(),
                  f.source == FeatureSource::detected ? "detected" : "overridden", f.position.x(), f.position.y(),
                  f.position.z(), f.confidence, f.cue.c_str());
    text += line;
  }
  const RoughAlignment& a = result.alignment;
  const float turn = Eigen::AngleAxisf(a.rotation).angle() * 180 / 3.14159265f;
  std::snprintf(line, sizeof line,
                "rough alignment: rotation %.1f deg, translation (%.2f, %.2f, %.2f) cm, scale (%.3f, %.3f, %.3f)\n",
                turn, a.translation.x(), a.translation.y(), a.translation.z(), a.scale.x(), a.scale.y(), a.scale.z());
  text += line;
  std::snprintf(line, sizeof line,
                "  vertical stretch: above brows %.3f, brows-eyes %.3f, eyes-nose base %.3f, nose base-chin %.3f\n",
                a.stretch.stretch(0), a.stretch.stretch(1), a.stretch.stretch(2), a.stretch.stretch(3));
  text += line;
  const RemeshDiagnostics& d = result.diagnostics;
  std::snprintf(line, sizeof line, "  feature residual before the RBF step: %.2f mm rms\n", d.rmsFeatureResidualMm);
  text += line;
  std::snprintf(line, sizeof line, "rbf: %d anchors (%d exponential)\n", d.rbfAnchors, d.exponentialAnchors);
  text += line;
  std::snprintf(line, sizeof line,
                "projection: %d vertices projected, %d in cavities or hidden, %d without scan data\n",
                d.projectedVertices, d.cavityVertices, d.missingVertices);
  text += line;
  return text;
}

}  // namespace orator::rig
