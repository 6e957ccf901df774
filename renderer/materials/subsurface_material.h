#pragma once
// Subsurface scattering material: skin, lips, gums, tongue, the sclera, a tooth's dentin. A
// dielectric coat that only reflects (the oily layer; two GGX lobes) over a body in which light
// scatters and is absorbed before it leaves elsewhere, found by a random walk through the
// mesh's volume (integrator/subsurface_walk.h), as Cycles, Arnold and RenderMan do it.
//
// At the surface (this class):
//   coat      f_c = w F(wo·wm) [(1 - m) D1 G2_1 + m D2 G2_2] / (4 |cos wo| |cos wi|)
//             F the dielectric Fresnel of index `ior` (materials/fresnel.h), D and G2 GGX
//             (materials/microfacet_ggx.h), w `specular`, m `lobe_mix`. Its directional albedo
//             E_c(wo) is tabulated (materials/microfacet_albedo.h).
//   entry     the rest, 1 - E_c(wo), enters the body: sample() returns it (MaterialSample::
//             subsurface) with a cosine-distributed direction into the surface and weight 1
//             (the coat is chosen with probability E_c(wo)). evaluate() and pdf() hold only the
//             coat: light reaches the body through the walk's exit, not through this point.
//   exit      where the walk leaves the body, light leaves (and arrives) through the exit lobe
//             f_x(wi) = (1 - E_c(wi)) / (pi (1 - Ē_c)),  Ē_c = 2 ∫ E_c mu dmu,
//             a Lambertian lobe dimmed where the coat reflects more, normalised to scatter all
//             that arrives: with an albedo of 1 the material neither loses nor gains energy.
// Entry and exit treat the boundary as index-matched, as Cycles' random walk does; the coat's
// Fresnel stands in for the interface.
//
// In the body (the medium): isotropic scattering, extinction sigma_t = 1 / radius per channel
// (radius is the mean free path, as Cycles' random walk reads its radius), single-scattering
// albedo omega per channel chosen so that a flat, semi-infinite body under diffuse light
// reflects exactly `albedo` (materials/chandrasekhar_h.h, singleScatteringAlbedoFor): the
// mapping is exact for this walk on a flat surface, not a fit to another renderer's; curved
// and thin parts (ears, nostrils, lids) reflect less and transmit the rest, as they should.
//
// Parameters (SubsurfaceParameters)
//   albedo     surface colour in [0, 1] per channel: what a thick, flat piece reflects under
//              diffuse light, coat excluded. Skin 0.2-0.6 in red.
//   radius     mean free path in cm per channel, > 0. Default: skin, from the measured reduced
//              coefficients of Jensen et al. 2001 ("A Practical Model for Subsurface Light
//              Transport", table 1, skin1: sigma_s' = 0.74, 0.88, 1.01 /mm, sigma_a = 0.032,
//              0.17, 0.48 /mm): 1 / (sigma_s' + sigma_a) = 1.30, 0.95, 0.67 mm in R, G, B.
//   ior        of the coat, > 1. Skin 1.4 (Tuchin, "Tissue Optics", stratum corneum 1.40-1.55);
//              enamel 1.63.
//   roughness  perceptual roughness (sqrt of GGX alpha) of the two coat lobes; skin about 0.5
//              and 0.7, wet tissue (lips, gums) 0.2-0.3.
//   lobe_mix   weight m of the second lobe, in [0, 1].
//   specular   w, the coat's reflectance scale in [0, 1] (lower in pores).
//   albedo_texture  optional: the albedo over the surface (materials/image_texture.h), read
//              where light enters the body, as Cycles does with no texture blur.
//   normal_texture  optional: a tangent-space normal map, for the coat and where light enters
//              and leaves the body.
#include <memory>

#include "materials/image_texture.h"
#include "materials/material.h"
#include "materials/microfacet_albedo.h"
#include "materials/microfacet_ggx.h"

namespace orator::render {

struct SubsurfaceParameters {
  Color albedo{0.6f, 0.4f, 0.3f};
  Color radius{0.130f, 0.095f, 0.067f};  // cm
  float ior = 1.4f;
  float roughness = 0.5f;
  float roughness_2 = 0.7f;
  float lobe_mix = 0.15f;
  float specular = 1.0f;
  // Where given, the albedo at each texture coordinate, in place of `albedo` (which then only
  // stands for the material in previews).
  std::shared_ptr<const ImageTexture> albedo_texture;
  // Where given, fine relief (pores, wrinkles) as a tangent-space normal map (Material::normalMap).
  std::shared_ptr<const ImageTexture> normal_texture;
};

// Where a walk leaves the body: f(wi) = (1 - E_c(wi)) / (pi (1 - Ē_c)) towards +z, sampled by
// the cosine. wo is ignored; a view from below sees nothing.
class SubsurfaceExitLobe final : public Material {
 public:
  explicit SubsurfaceExitLobe(const DirectionalAlbedo& coat_albedo);
  Color evaluate(const Vec3& wo, const Vec3& wi) const override;
  float pdf(const Vec3& wo, const Vec3& wi) const override;
  std::optional<MaterialSample> sample(const Vec3& wo, float u_lobe, const Vec2& u) const override;
  Color albedo() const override { return Color::Ones(); }
  PreviewSurface preview() const override { return {}; }

 private:
  const DirectionalAlbedo& coat_albedo_;
  float scale_;  // 1 / (1 - Ē_c)
};

class SubsurfaceMaterial final : public Material, public SubsurfaceBody {
 public:
  // Throws std::invalid_argument naming the parameter that is out of range.
  explicit SubsurfaceMaterial(const SubsurfaceParameters& parameters);
  SubsurfaceMaterial(const SubsurfaceMaterial&) = delete;
  SubsurfaceMaterial& operator=(const SubsurfaceMaterial&) = delete;

  Color evaluate(const Vec3& wo, const Vec3& wi) const override;
  float pdf(const Vec3& wo, const Vec3& wi) const override;
  std::optional<MaterialSample> sample(const Vec3& wo, float u_lobe, const Vec2& u) const override;
  Color albedo() const override { return parameters_.albedo; }
  Color albedoAt(const Vec2& uv) const override;
  PreviewSurface preview() const override;
  const SubsurfaceBody* subsurface() const override { return this; }
  const ImageTexture* normalMap() const override { return parameters_.normal_texture.get(); }
  SubsurfaceMedium mediumFor(const Color& albedo) const override;
  const Material& exitLobe() const override { return exit_lobe_; }

  // E_c(wo): the part of light from wo that the coat reflects.
  float coatAlbedo(const Vec3& wo) const { return coat_albedo_.albedo(std::abs(wo.z())); }
  const SubsurfaceParameters& parameters() const { return parameters_; }

 private:
  float coatPdf(const Vec3& wo, const Vec3& wi) const;  // of the coat lobes alone, mixed

  SubsurfaceParameters parameters_;
  GgxDistribution lobe_1_, lobe_2_;
  DirectionalAlbedo coat_albedo_;
  SubsurfaceExitLobe exit_lobe_;
  SubsurfaceMedium medium_;  // without a texture
};

}  // namespace orator::render
