#include "materials/subsurface_material.h"

#include "materials/chandrasekhar_h.h"
#include "materials/fresnel.h"
#include "materials/shading_frame.h"
#include "sampling/concentric_disk.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace orator::render {
namespace {

constexpr float kPi = 3.14159265358979323846f;

// Two-sided: a view from below (wo.z < 0) sees the same material mirrored, as the diffuse
// material does; the body then lies above.
Vec3 mirrored(const Vec3& w, float side) { return Vec3(w.x(), w.y(), side * w.z()); }

GgxDistribution lobeFrom(float roughness) { return GgxDistribution(roughness * roughness); }

void requireInRange(bool in_range, const std::string& what) {
  if (!in_range) throw std::invalid_argument("subsurface material: " + what);
}

// The single-scattering coat lobe's weight F G2 / G1 for the visible normal that u picks.
DirectionalAlbedo::Sample coatSample(const GgxDistribution& lobe, float ior, const Vec3& wo, const Vec2& u) {
  const Vec3 wm = lobe.sampleVisibleNormal(wo, u);
  const Vec3 wi = reflect(wo, wm);
  if (!sameHemisphere(wo, wi)) return {Vec2(0, 0), 0};
  return {Vec2(fresnelDielectric(wo.dot(wm), ior) * lobe.G2(wo, wi) / lobe.G1(wo), 1), 1};
}

}  // namespace

SubsurfaceExitLobe::SubsurfaceExitLobe(const DirectionalAlbedo& coat_albedo) : coat_albedo_(coat_albedo) {
  // Ē_c = 2 ∫0^1 E_c(mu) mu dmu by the midpoint rule.
  constexpr int kSteps = 1024;
  double mean = 0;
  for (int k = 0; k < kSteps; ++k) {
    const double mu = (k + 0.5) / kSteps;
    mean += 2 * coat_albedo.albedo(float(mu)) * mu / kSteps;
  }
  scale_ = float(1 / (1 - mean));
}

Color SubsurfaceExitLobe::evaluate(const Vec3&, const Vec3& wi) const {
  if (wi.z() <= 0) return Color::Zero();
  return Color::Constant((1 - coat_albedo_.albedo(wi.z())) * scale_ / kPi);
}

float SubsurfaceExitLobe::pdf(const Vec3&, const Vec3& wi) const { return wi.z() > 0 ? wi.z() / kPi : 0; }

std::optional<MaterialSample> SubsurfaceExitLobe::sample(const Vec3&, float, const Vec2& u) const {
  // Malley's method, as the diffuse material samples.
  const Vec2 d = concentricSampleDisk(u);
  const float z = std::sqrt(std::max(0.0f, 1 - d.squaredNorm()));
  if (z == 0) return std::nullopt;
  MaterialSample s;
  s.wi = Vec3(d.x(), d.y(), z);
  s.pdf = z / kPi;
  s.weight = Color::Constant((1 - coat_albedo_.albedo(z)) * scale_);
  s.diffuse = true;
  return s;
}

SubsurfaceMaterial::SubsurfaceMaterial(const SubsurfaceParameters& p)
    : parameters_(p),
      lobe_1_(lobeFrom(p.roughness)),
      lobe_2_(lobeFrom(p.roughness_2)),
      coat_albedo_(
          [this](const Vec3& wo, const Vec2& u) {
            const float m = parameters_.lobe_mix, w = parameters_.specular;
            const DirectionalAlbedo::Sample a = coatSample(lobe_1_, parameters_.ior, wo, u);
            const DirectionalAlbedo::Sample b = coatSample(lobe_2_, parameters_.ior, wo, u);
            return DirectionalAlbedo::Sample{w * ((1 - m) * a.value + m * b.value), a.pattern + 2 * b.pattern};
          },
          false, false),
      exit_lobe_(coat_albedo_) {
  requireInRange(p.albedo.allFinite() && p.albedo.minCoeff() >= 0 && p.albedo.maxCoeff() <= 1,
                 "albedo must lie in [0, 1] in every channel");
  requireInRange(p.radius.allFinite() && p.radius.minCoeff() > 0, "radius must be positive in every channel");
  requireInRange(std::isfinite(p.ior) && p.ior > 1, "ior must be greater than 1");
  requireInRange(p.roughness >= 0 && p.roughness <= 1 && p.roughness_2 >= 0 && p.roughness_2 <= 1,
                 "roughness must lie in [0, 1]");
  requireInRange(p.lobe_mix >= 0 && p.lobe_mix <= 1, "lobe_mix must lie in [0, 1]");
  requireInRange(p.specular >= 0 && p.specular <= 1, "specular must lie in [0, 1]");
  for (int c = 0; c < 3; ++c) {
    medium_.extinction[c] = 1 / p.radius[c];
    medium_.single_scattering_albedo[c] = float(singleScatteringAlbedoFor(p.albedo[c]));
  }
}

Color SubsurfaceMaterial::albedoAt(const Vec2& uv) const {
  if (!parameters_.albedo_texture) return parameters_.albedo;
  return parameters_.albedo_texture->lookup(uv).cwiseMax(0.0f).cwiseMin(1.0f);
}

SubsurfaceMedium SubsurfaceMaterial::mediumFor(const Color& albedo) const {
  if (albedo == parameters_.albedo) return medium_;
  SubsurfaceMedium medium = medium_;
  for (int c = 0; c < 3; ++c) medium.single_scattering_albedo[c] = float(singleScatteringAlbedoFor(albedo[c]));
  return medium;
}

PreviewSurface SubsurfaceMaterial::preview() const {
  return {parameters_.albedo, 0, parameters_.roughness, parameters_.ior, 1};
}

Color SubsurfaceMaterial::evaluate(const Vec3& wo_in, const Vec3& wi_in) const {
  const float side = wo_in.z() < 0 ? -1.0f : 1.0f;
  const Vec3 wo = mirrored(wo_in, side), wi = mirrored(wi_in, side);
  if (wo.z() <= 0 || wi.z() <= 0) return Color::Zero();
  const Vec3 wm = (wo + wi).normalized();
  const float m = parameters_.lobe_mix;
  const float d_g = (1 - m) * lobe_1_.D(wm) * lobe_1_.G2(wo, wi) + m * lobe_2_.D(wm) * lobe_2_.G2(wo, wi);
  const float f = parameters_.specular * fresnelDielectric(wo.dot(wm), parameters_.ior) * d_g / (4 * wo.z() * wi.z());
  return Color::Constant(f);
}

float SubsurfaceMaterial::coatPdf(const Vec3& wo, const Vec3& wi) const {
  const Vec3 wm = (wo + wi).normalized();
  const float m = parameters_.lobe_mix;
  // dwm/dwi = 1 / (4 |wo·wm|) (Walter et al. 2007, eq. 14).
  return ((1 - m) * lobe_1_.visibleNormalPdf(wo, wm) + m * lobe_2_.visibleNormalPdf(wo, wm)) / (4 * wo.dot(wm));
}

float SubsurfaceMaterial::pdf(const Vec3& wo_in, const Vec3& wi_in) const {
  const float side = wo_in.z() < 0 ? -1.0f : 1.0f;
  const Vec3 wo = mirrored(wo_in, side), wi = mirrored(wi_in, side);
  if (wo.z() <= 0 || wi.z() <= 0) return 0;
  return coatAlbedo(wo) * coatPdf(wo, wi);
}

std::optional<MaterialSample> SubsurfaceMaterial::sample(const Vec3& wo_in, float u_lobe, const Vec2& u) const {
  if (wo_in.z() == 0) return std::nullopt;
  const float side = wo_in.z() < 0 ? -1.0f : 1.0f;
  const Vec3 wo = mirrored(wo_in, side);
  const float coat = coatAlbedo(wo);
  MaterialSample s;
  if (u_lobe >= coat) {
    // Into the body, cosine-distributed (Malley's method); weight (1 - E_c) / (1 - E_c).
    const Vec2 d = concentricSampleDisk(u);
    const float z = std::sqrt(std::max(0.0f, 1 - d.squaredNorm()));
    if (z == 0) return std::nullopt;
    s.wi = mirrored(Vec3(d.x(), d.y(), -z), side);
    s.pdf = (1 - coat) * z / kPi;
    s.weight = Color::Ones();
    s.subsurface = true;
    return s;
  }
  const GgxDistribution& lobe = u_lobe < coat * parameters_.lobe_mix ? lobe_2_ : lobe_1_;
  const Vec3 wi = reflect(wo, lobe.sampleVisibleNormal(wo, u));
  if (wi.z() <= 0) return std::nullopt;
  s.pdf = coat * coatPdf(wo, wi);
  if (!(s.pdf > 0)) return std::nullopt;
  s.wi = mirrored(wi, side);
  s.weight = evaluate(wo, wi) * (wi.z() / s.pdf);
  return s;
}

}  // namespace orator::render
