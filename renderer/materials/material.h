#pragma once
// The one interface every material sits behind: evaluate, sample, pdf.
//
// All directions are in the local shading frame (materials/shading_frame.h): +z is the shading
// normal. wo (towards the viewer) and wi (towards the light) both point away from the surface
// point. Transport is of radiance (the integrator is unidirectional), so a transmitting material
// includes the 1/eta^2 radiance scaling in evaluate() and in MaterialSample::weight.
//
// No function here throws or allocates; constructors of the materials validate their parameters.
#include "description/scene_description.h"

#include <Eigen/Core>
#include <optional>

namespace orator::render {

using Vec2 = Eigen::Vector2f;

struct MaterialSample {
  Vec3 wi;        // sampled direction, unit length
  Color weight;   // f(wo, wi) * |cos(wi)| / pdf
  float pdf = 0;  // solid-angle pdf of wi
  bool transmission = false;
  // A diffuse (not glossy) reflection: the integrator counts it against the diffuse depth limit.
  bool diffuse = false;
  // Relative index n(wi side) / n(wo side) of the interface crossed; 1 for reflection. The weight
  // of a transmission already holds 1/eta^2; an integrator that wants Russian roulette to see
  // the throughput without that scaling multiplies by eta^2 (pbrt-v4's "etaScale").
  float eta = 1;
  // Light enters the material's body (Material::subsurface()): wi points into the surface, and
  // the integrator walks the body to find where the light leaves.
  bool subsurface = false;
};

class Material;
class ImageTexture;

// A subsurface body's medium, per RGB channel.
struct SubsurfaceMedium {
  Color extinction;                 // sigma_t in 1/cm
  Color single_scattering_albedo;  // omega = sigma_s / sigma_t
};

// What the integrator needs to walk a subsurface material's body (materials/subsurface_material.h):
// the medium for the albedo where light enters (Material::albedoAt: textures vary it over the
// surface; the integrator looks it up once per vertex), and the lobe through which light leaves.
class SubsurfaceBody {
 public:
  virtual ~SubsurfaceBody() = default;
  virtual SubsurfaceMedium mediumFor(const Color& albedo) const = 0;
  virtual const Material& exitLobe() const = 0;
};

// How a material reads in an interchange format's simple surface (USD's UsdPreviewSurface,
// OBJ's MTL): an approximation for layout and review, not what the path tracer computes.
struct PreviewSurface {
  Color diffuse{0.8f, 0.8f, 0.8f};  // diffuse albedo, or a metal's colour at normal incidence
  float metallic = 0;
  float roughness = 1;  // perceptual: the square root of GGX's alpha
  float ior = 1.5f;
  float opacity = 1;  // 0: clear (a dielectric; the tint goes in `diffuse`)
};

class Material {
 public:
  virtual ~Material() = default;
  // BSDF value f, without the cosine.
  virtual Color evaluate(const Vec3& wo, const Vec3& wi) const = 0;
  // Solid-angle pdf that sample() returns wi.
  virtual float pdf(const Vec3& wo, const Vec3& wi) const = 0;
  // u_lobe picks a lobe (reflection vs transmission), u picks the direction; both uniform in
  // [0,1). No value when the sampled direction carries no energy (e.g. reflected below the
  // horizon); that probability is missing from pdf() as well.
  virtual std::optional<MaterialSample> sample(const Vec3& wo, float u_lobe, const Vec2& u) const = 0;
  // For the albedo AOV (denoisers): a reflectance-like colour in [0,1].
  virtual Color albedo() const = 0;
  // The same at a texture coordinate, for a textured material.
  virtual Color albedoAt(const Vec2& uv) const {
    (void)uv;
    return albedo();
  }
  virtual PreviewSurface preview() const = 0;
  // n(far side) / n(wo's side) of the interface that a transmission from wo crosses; 1 for a
  // material that transmits nothing. The integrator needs it for light reaching a point through
  // shadow-free covers (MaterialSample::eta tells it for sampled directions).
  virtual float transmissionEta(const Vec3& wo) const {
    (void)wo;
    return 1;
  }
  // A tangent-space normal map (RGB = n / 2 + 1/2, tangent +u, bitangent +v) that bends the
  // shading normal; null for none.
  virtual const ImageTexture* normalMap() const { return nullptr; }
  // The body that MaterialSample::subsurface samples enter; null for a material without one.
  virtual const SubsurfaceBody* subsurface() const { return nullptr; }
};

}  // namespace orator::render
