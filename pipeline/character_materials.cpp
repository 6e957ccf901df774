#include "pipeline/character_materials.h"

#include "materials/diffuse_material.h"
#include "materials/rough_dielectric.h"
#include "materials/subsurface_material.h"

namespace orator::pipeline {
namespace {

// Wet tissue: a smooth, mucous coat (the tear film, saliva) of water's index over a body that
// scatters over about a millimetre, redder light furthest.
render::SubsurfaceParameters wetTissue(const render::Color& albedo, float roughness) {
  render::SubsurfaceParameters p;
  p.albedo = albedo;
  p.radius = {0.10f, 0.06f, 0.045f};
  p.ior = 1.38f;
  p.roughness = roughness;
  p.roughness_2 = 2 * roughness;
  p.lobe_mix = 0.2f;
  return p;
}

std::shared_ptr<const render::Material> subsurface(const render::SubsurfaceParameters& p) {
  return std::make_shared<render::SubsurfaceMaterial>(p);
}

std::shared_ptr<const render::ImageTexture> texture(const std::filesystem::path& file) {
  return file.empty() ? nullptr : std::make_shared<render::ImageTexture>(file);
}

}  // namespace

std::shared_ptr<const render::Material> skinMaterial(const shot::CharacterSpec& spec,
                                                     const CharacterTextureFiles* textures) {
  // The stratum corneum's index 1.4 and a dual-lobe coat: a sharp sheen from the skin's oil and a
  // broad one from its fine relief (d'Eon & Luebke, GPU Gems 3 ch. 14, fit two lobes to measured
  // skin); Jensen et al. 2001's mean free paths (subsurface_material.h defaults).
  render::SubsurfaceParameters p;
  p.albedo = spec.skin_color;
  p.ior = 1.4f;
  p.roughness = 0.45f;
  p.roughness_2 = 0.75f;
  p.lobe_mix = 0.3f;
  if (textures) {
    p.albedo_texture = texture(textures->skin_albedo);
    p.normal_texture = texture(textures->skin_normal);
  }
  return subsurface(p);
}

std::shared_ptr<const render::Material> partMaterial(const std::string& group, const shot::CharacterSpec& spec,
                                                     const CharacterTextureFiles* textures) {
  // Albedos are mid-tones of reference photographs; the cornea is Gullstrand's model eye's
  // n = 1.376.
  if (group == "cornea") return std::make_shared<render::RoughDielectric>(1.376f, render::GgxDistribution(0.02f));
  if (group == "iris") {
    if (!textures) return std::make_shared<render::DiffuseMaterial>(spec.iris_color);
    // The stroma scatters within a fraction of a millimetre; its coat is the cornea's business.
    render::SubsurfaceParameters p = wetTissue(spec.iris_color, 0.5f);
    p.radius = {0.02f, 0.015f, 0.012f};
    p.specular = 0;
    p.albedo_texture = texture(textures->iris);
    return subsurface(p);
  }
  if (group == "pupil") return std::make_shared<render::DiffuseMaterial>(render::Color(0.01f, 0.01f, 0.01f));
  if (group == "sclera") {
    // Under the tear film; the sclera's collagen scatters over a fraction of a millimetre.
    render::SubsurfaceParameters p = wetTissue({0.80f, 0.76f, 0.72f}, 0.12f);
    p.radius = {0.06f, 0.05f, 0.045f};
    if (textures) p.albedo_texture = texture(textures->sclera);
    return subsurface(p);
  }
  if (group == "teeth") {
    // Enamel (index 1.63) over dentin that scatters light over about a millimetre.
    render::SubsurfaceParameters p;
    p.albedo = {0.80f, 0.76f, 0.66f};
    p.radius = {0.12f, 0.10f, 0.08f};
    p.ior = 1.63f;
    p.roughness = 0.2f;
    p.roughness_2 = 0.4f;
    p.lobe_mix = 0.2f;
    if (textures) p.albedo_texture = texture(textures->teeth);
    return subsurface(p);
  }
  if (group == "gum") return subsurface(wetTissue({0.60f, 0.28f, 0.28f}, 0.25f));
  if (group == "tongue") return subsurface(wetTissue({0.62f, 0.30f, 0.30f}, 0.35f));
  if (group == "mouth") return subsurface(wetTissue({0.42f, 0.16f, 0.16f}, 0.25f));
  return std::make_shared<render::DiffuseMaterial>(render::Color(0.5f, 0.5f, 0.5f));
}

}  // namespace orator::pipeline
