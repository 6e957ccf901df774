#include "materials/microfacet_ggx.h"

#include "materials/shading_frame.h"
#include "sampling/sin_cos.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace orator::render {

namespace {

constexpr float kPi = 3.14159265358979323846f;

float clampedAlpha(float alpha, const char* name) {
  if (!(alpha >= 0) || !std::isfinite(alpha))
    throw std::invalid_argument(std::string("GGX roughness ") + name + " must be a finite number >= 0 (got " +
                                std::to_string(alpha) + ")");
  return std::max(alpha, GgxDistribution::kMinAlpha);
}

}  // namespace

GgxDistribution::GgxDistribution(float alpha_x, float alpha_y)
    : alpha_x_(clampedAlpha(alpha_x, "alpha_x")), alpha_y_(clampedAlpha(alpha_y, "alpha_y")) {}

float GgxDistribution::D(const Vec3& wm) const {
  if (wm.z() <= 0) return 0;
  const float s = Vec3(wm.x() / alpha_x_, wm.y() / alpha_y_, wm.z()).squaredNorm();
  return 1 / (kPi * alpha_x_ * alpha_y_ * s * s);
}

float GgxDistribution::lambda(const Vec3& w) const {
  const float projected_slope2 = alpha_x_ * alpha_x_ * w.x() * w.x() + alpha_y_ * alpha_y_ * w.y() * w.y();
  if (projected_slope2 == 0) return 0;
  const float a2_tan2 = projected_slope2 / (w.z() * w.z());  // alpha(phi)^2 tan^2(theta)
  if (!std::isfinite(a2_tan2)) return std::numeric_limits<float>::infinity();
  // (sqrt(1 + x) - 1) / 2 rewritten as x / (2 (1 + sqrt(1 + x))): no cancellation for small x.
  return a2_tan2 / (2 * (1 + std::sqrt(1 + a2_tan2)));
}

float GgxDistribution::visibleNormalPdf(const Vec3& w, const Vec3& wm) const {
  const float cos_w = absCosTheta(w);
  if (cos_w == 0) return 0;
  const Vec3 w_up = w.z() < 0 ? Vec3(-w) : w;
  return G1(w) * std::max(0.0f, w_up.dot(wm)) * D(wm) / cos_w;
}

Vec3 GgxDistribution::sampleVisibleNormal(const Vec3& w, const Vec2& u) const {
  const Vec3 w_up = w.z() < 0 ? Vec3(-w) : w;
  // Heitz 2018 §3.2: stretch the view into the configuration where the microsurface is a
  // hemisphere of radius 1.
  const Vec3 vh = Vec3(alpha_x_ * w_up.x(), alpha_y_ * w_up.y(), w_up.z()).normalized();
  // §4.1: a basis around vh; any tangent will do when vh is the pole.
  const float lensq = vh.x() * vh.x() + vh.y() * vh.y();
  const Vec3 t1 = lensq > 0 ? Vec3(Vec3(-vh.y(), vh.x(), 0) / std::sqrt(lensq)) : Vec3(1, 0, 0);
  const Vec3 t2 = vh.cross(t1);
  // §4.2: a uniform point on the hemisphere's projected area (a disk, with the half hidden by the
  // view squeezed by s).
  const float r = std::sqrt(u.x());
  const SinCos phi = sinCos2Pi(u.y());
  const float p1 = r * phi.cos;
  const float s = 0.5f * (1 + vh.z());
  const float p2 = (1 - s) * std::sqrt(std::max(0.0f, 1 - p1 * p1)) + s * r * phi.sin;
  // §4.3: lift it onto the hemisphere; §3.4: unstretch the normal.
  const Vec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0f, 1 - p1 * p1 - p2 * p2)) * vh;
  return Vec3(alpha_x_ * nh.x(), alpha_y_ * nh.y(), std::max(0.0f, nh.z())).normalized();
}

}  // namespace orator::render
