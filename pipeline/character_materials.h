#pragma once
// The head's materials (issue 16): subsurface skin, wet gums, tongue and mouth lining, the
// sclera, teeth with an enamel coat, a clear cornea. Parameters, units and sources are in
// docs/shot-format.md ("Character materials") and materials/subsurface_material.h.
#include <memory>
#include <string>

#include "materials/material.h"
#include "pipeline/character_textures.h"
#include "shot/shot.h"

namespace orator::pipeline {

// `textures`: the character's maps (albedo and normal for the skin, albedo for the iris, sclera
// and teeth); null: plain colours. The roughness and specular maps are not read yet.
std::shared_ptr<const render::Material> skinMaterial(const shot::CharacterSpec& spec,
                                                     const CharacterTextureFiles* textures = nullptr);
// For a part's material group: "sclera", "iris", "pupil", "teeth", "gum", "tongue", "mouth",
// "cornea"; anything else reads as mid-grey diffuse.
std::shared_ptr<const render::Material> partMaterial(const std::string& group, const shot::CharacterSpec& spec,
                                                     const CharacterTextureFiles* textures = nullptr);

}  // namespace orator::pipeline
