#include "materials/diffuse_material.h"

#include "materials/shading_frame.h"
#include "sampling/concentric_disk.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orator::render {

namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr float kInvPi = 1 / kPi;

}  // namespace

DiffuseMaterial::DiffuseMaterial(const Color& albedo) : albedo_(albedo) {
  if (!(albedo.minCoeff() >= 0 && albedo.maxCoeff() <= 1))
    throw std::invalid_argument("diffuse albedo must lie in [0, 1] in every channel");
}

Color DiffuseMaterial::evaluate(const Vec3& wo, const Vec3& wi) const {
  if (!sameHemisphere(wo, wi)) return Color::Zero();
  return albedo_ * kInvPi;
}

float DiffuseMaterial::pdf(const Vec3& wo, const Vec3& wi) const {
  if (!sameHemisphere(wo, wi)) return 0;
  return absCosTheta(wi) * kInvPi;
}

std::optional<MaterialSample> DiffuseMaterial::sample(const Vec3& wo, float, const Vec2& u) const {
  if (wo.z() == 0) return std::nullopt;
  // Malley's method: a uniform point on the disk lifted onto the hemisphere is cosine-distributed.
  const Vec2 d = concentricSampleDisk(u);
  const float z = std::sqrt(std::max(0.0f, 1 - d.squaredNorm()));
  if (z == 0) return std::nullopt;
  MaterialSample s;
  s.wi = Vec3(d.x(), d.y(), std::copysign(z, wo.z()));
  s.pdf = z * kInvPi;
  s.weight = albedo_;  // (albedo / pi) cos / (cos / pi)
  s.diffuse = true;
  return s;
}

}  // namespace orator::render
