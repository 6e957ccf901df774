#pragma once
// The head's materials (issue 16): subsurface skin, wet gums, tongue and mouth lining, the
// sclera, teeth with an enamel coat, a clear cornea. Parameters, units and sources are in
// docs/shot-format.md ("Character materials") and materials/subsurface_material.h.
#include <memory>
#include <string>

#include "materials/material.h"
#include "shot/shot.h"

namespace orator::pipeline {

std::shared_ptr<const render::Material> skinMaterial(const shot::CharacterSpec& spec);
// For a part's material group: "sclera", "iris", "pupil", "teeth", "gum", "tongue", "mouth",
// "cornea"; anything else reads as mid-grey diffuse.
std::shared_ptr<const render::Material> partMaterial(const std::string& group, const shot::CharacterSpec& spec);

}  // namespace orator::pipeline
