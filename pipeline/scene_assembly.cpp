#include "pipeline/scene_assembly.h"

#include "lights/environment_map.h"
#include "materials/diffuse_material.h"
#include "materials/rough_conductor.h"
#include "materials/rough_dielectric.h"
#include "materials/subsurface_material.h"

#include <cmath>

#include "pipeline/character_geometry.h"
#include "pipeline/character_textures.h"
#include "pipeline/obj_mesh_loader.h"
#include "template/part_placement.h"

namespace orator::pipeline {
namespace {

std::shared_ptr<const render::Material> makeMaterial(const shot::MaterialSpec& spec, bool energy_compensation) {
  using Type = shot::MaterialSpec::Type;
  const render::EnergyCompensation compensation =
      energy_compensation ? render::EnergyCompensation::kOn : render::EnergyCompensation::kOff;
  switch (spec.type) {
    case Type::Diffuse:
      return std::make_shared<render::DiffuseMaterial>(spec.color);
    case Type::Conductor: {
      const render::ComplexIor ior =
          spec.preset.empty() ? render::ComplexIor{spec.eta, spec.k} : *render::measuredConductorIor(spec.preset);
      return std::make_shared<render::RoughConductor>(ior, render::GgxDistribution(spec.roughness), compensation);
    }
    case Type::Dielectric:
      return std::make_shared<render::RoughDielectric>(spec.ior, render::GgxDistribution(spec.roughness), spec.tint,
                                                       compensation);
    case Type::Subsurface: {
      // The shot gives GGX alpha, the material perceptual roughness (its square root).
      render::SubsurfaceParameters p;
      p.albedo = spec.color;
      p.radius = spec.radius_mm * 0.1f;  // mm to cm
      p.ior = spec.ior;
      p.roughness = std::sqrt(spec.roughness);
      p.roughness_2 = std::sqrt(spec.roughness_2);
      p.lobe_mix = spec.lobe_mix;
      p.specular = spec.specular;
      return std::make_shared<render::SubsurfaceMaterial>(p);
    }
  }
  return nullptr;
}

}  // namespace

render::SceneDescription assembleScene(const shot::Shot& shot, const std::optional<Character>& character,
                                       bool textured) {
  render::SceneDescription scene;
  scene.camera = shot.camera;
  scene.point_lights = shot.point_lights;
  scene.distant_lights = shot.distant_lights;
  scene.rect_lights = shot.rect_lights;
  scene.sphere_lights = shot.sphere_lights;
  scene.background = shot.render.background;
  std::vector<LocatedIssue> issues;
  for (const shot::ObjectSpec& object : shot.objects) {
    const int material = int(scene.materials.size());
    const shot::MaterialSpec& spec = object.material;
    if (!spec.preset.empty() && !render::measuredConductorIor(spec.preset)) {
      issues.push_back({spec.preset_location,
                        "unknown conductor preset '" + spec.preset + "' (expected gold, silver, copper or aluminium)",
                        spec.preset_key_path});
      continue;
    }
    try {
      scene.materials.push_back(makeMaterial(object.material, shot.render.energy_compensation));
      if (object.subdivision_level) {
        render::SubdivisionSurface surface = loadObjSubdivisionSurface(object.mesh, *object.subdivision_level);
        surface.name = object.name;
        surface.material = material;
        scene.subdivision_surfaces.push_back(std::move(surface));
      } else {
        render::TriangleMesh mesh = loadObjTriangles(object.mesh);
        mesh.name = object.name;
        mesh.material = material;
        scene.meshes.push_back(std::move(mesh));
      }
    } catch (const InputError& e) {
      issues.push_back({object.mesh_location, e.what(), object.mesh_key_path});
    } catch (const std::invalid_argument& e) {
      issues.push_back({object.mesh_location, object.name + ": " + e.what(), object.mesh_key_path});
    }
  }
  if (character) {
    // The bare template keeps its own parts; a face of its own has them placed on it (§IV-B).
    const bool ownFace = character->spec.face.has_value();
    const std::optional<CharacterTextureFiles> textures =
        textured ? std::optional(characterTextures(*character)) : std::nullopt;
    addHeadGeometry(character->skin,
                    ownFace ? rig::placePartsOnSkin(headTemplate(), character->skin) : headTemplate().parts,
                    character->spec, scene, false, textures ? &*textures : nullptr);
  }
  if (shot.environment) {
    const shot::EnvironmentSpec& spec = *shot.environment;
    render::EnvironmentLight environment;
    environment.uniform_radiance = spec.color;
    environment.intensity = spec.intensity;
    environment.rotation_y_degrees = spec.rotation_degrees;
    if (!spec.map.empty()) {
      try {
        render::EnvironmentImage image = render::readEnvironmentImage(spec.map);
        environment.width = image.width;
        environment.height = image.height;
        environment.rgb = std::move(image.rgb);
      } catch (const std::runtime_error& e) {
        issues.push_back({spec.map_location, e.what(), spec.map_key_path});
      }
    }
    scene.environment = std::move(environment);
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  return scene;
}

ShotScene loadShotScene(const shot::Shot& shot, ScanResolution scans) {
  ShotScene result;
  std::vector<LocatedIssue> issues;
  try {
    result.character = resolveCharacter(shot, scans);
  } catch (const InputError& e) {
    issues = e.issues();
  }
  try {
    // Without its face, the character is left out rather than reported twice.
    result.scene =
        assembleScene(shot, issues.empty() ? result.character : std::nullopt, scans == ScanResolution::Remesh);
  } catch (const InputError& e) {
    issues.insert(issues.end(), e.issues().begin(), e.issues().end());
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  return result;
}

render::FrameScene prepareFrameScene(const shot::Shot& shot, const render::SceneDescription& scene) {
  try {
    return render::FrameScene(scene, shot.render.settings.shutter_close > shot.render.settings.shutter_open);
  } catch (const std::invalid_argument& e) {
    throw InputError({shot.file.string()}, e.what(), "objects");
  }
}

render::RenderSettings renderSettingsFor(const shot::Shot& shot, int frame, int threads) {
  render::RenderSettings settings = shot.render.settings;
  settings.frame = frame;
  settings.threads = threads;
  return settings;
}

}  // namespace orator::pipeline
