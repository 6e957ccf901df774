// Notation: sagittal vectors are (y, z); a rotation by θ about +X turns (y, z) by θ. The
// ramus hinge R is the outer joint and the ear hinge E hangs from it, so with a = E − R,
// b = point − E and s = target − R the point reaches R + Rot(θ_ramus)(a + Rot(θ_ear) b).
#include "face/jaw_solver.h"

#include <cmath>
#include <vector>

namespace orator::rig {
namespace {

constexpr double kPi = 3.14159265358979323846;
// cm: a target reached closer than a micrometre counts as reached (float skin positions of
// a head resolve about 0.01 µm).
constexpr double kReachedTolerance = 1e-4;

Eigen::Vector2d sagittal(const Eigen::Vector3d& v) { return {v.y(), v.z()}; }
double angleOf(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }
Eigen::Vector2d rotated(const Eigen::Vector2d& v, double angle) { return Eigen::Rotation2Dd(angle) * v; }
double wrap(double angle) { return std::remainder(angle, 2 * kPi); }

// The angle in [0, high] nearest to `angle` around the circle: |Rot(θ)u − v| grows with the
// angular distance of θ from its unconstrained optimum, so clamping this way minimises it
// over the interval.
double clampAngle(double angle, double high) {
  const double middle = 0.5 * high;
  return std::fmin(std::fmax(middle + wrap(angle - middle), 0.0), high);
}

struct Chain {
  Eigen::Vector2d a, b, s;

  Eigen::Vector2d reached(const JawPose& pose) const { return rotated(a + rotated(b, pose.earHinge), pose.ramusHinge); }
  // The best ramus angle for a given ear angle, and the converse, within [0, max].
  double bestRamus(double ear, double max) const { return clampAngle(angleOf(s) - angleOf(a + rotated(b, ear)), max); }
  double bestEar(double ramus, double max) const {
    return clampAngle(angleOf(rotated(s, -ramus) - a) - angleOf(b), max);
  }
};

}  // namespace

JawSolution solveJawPose(const JawHinges& hinges, const JawLimits& limits, const Eigen::Vector3d& point,
                         const Eigen::Vector3d& target) {
  const Chain chain{sagittal(hinges.ear - hinges.ramus), sagittal(point - hinges.ear), sagittal(target - hinges.ramus)};
  const double earMax = limits.maxEarHinge, ramusMax = limits.maxRamusHinge;
  auto inside = [&](const JawPose& p) {
    return p.earHinge >= 0 && p.earHinge <= earMax && p.ramusHinge >= 0 && p.ramusHinge <= ramusMax;
  };

  // The neutral pose first: a corner of the limits, and the exact answer to a zero motion.
  std::vector<JawPose> candidates = {JawPose{}};
  // Interior stationary points. Exact ones: |s| = |a + Rot(θ_ear) b| fixes θ_ear up to its
  // sign (the law of cosines), then θ_ramus aims the chain at the target.
  const double la = chain.a.norm(), lb = chain.b.norm();
  const double cosine = (chain.s.squaredNorm() - la * la - lb * lb) / (2 * la * lb);
  const double between = angleOf(chain.b) - angleOf(chain.a);
  if (std::fabs(cosine) <= 1)
    for (double sign : {1.0, -1.0}) {
      const double ear = wrap(sign * std::acos(cosine) - between);
      const JawPose p{ear, wrap(angleOf(chain.s) - angleOf(chain.a + rotated(chain.b, ear)))};
      if (inside(p)) candidates.push_back(p);
    }
  // Inexact ones: b turned along ±a, where the reach from the ramus hinge is extreme.
  for (double offset : {0.0, kPi}) {
    const double ear = wrap(offset - between);
    if (ear >= 0 && ear <= earMax) candidates.push_back({ear, chain.bestRamus(ear, ramusMax)});
  }
  // The edges of the box of limits, where one angle is held.
  for (double ear : {0.0, earMax}) candidates.push_back({ear, chain.bestRamus(ear, ramusMax)});
  for (double ramus : {0.0, ramusMax}) candidates.push_back({chain.bestEar(ramus, earMax), ramus});

  JawSolution best;
  double bestSagittal = (chain.reached(best.pose) - chain.s).norm();
  for (const JawPose& p : candidates) {
    const double r = (chain.reached(p) - chain.s).norm();
    if (r < bestSagittal) bestSagittal = r, best.pose = p;
  }
  best.residual = std::hypot(bestSagittal, target.x() - point.x());
  best.clampedToLimits = bestSagittal > kReachedTolerance;
  return best;
}

}  // namespace orator::rig
