#pragma once
// The character's head as renderer geometry: the rig's template (plain data, Eigen) becomes a
// subdivision surface for the skin and triangle meshes for the parts, one per material, with the
// names the per-frame pose finds them by (character_pose.h): "skin", and "PART:GROUP" for the
// parts (e.g. "lower_teeth:teeth").
#include "description/scene_description.h"
#include "pipeline/character_textures.h"
#include "shot/shot.h"
#include "template/head_template.h"

namespace orator::pipeline {

// Appends the head's materials, skin and parts to `scene`: the skin at `skin` (template
// topology and frame) and `parts` as given, both moved by spec.position. `animated`: the lower
// jaw's parts will be posed frame by frame (they are marked deforming, for refits). `textures`:
// the character's maps (character_textures.h); null renders plain colours (contact sheets).
void addHeadGeometry(const rig::Shape& skin, const rig::HeadParts& parts, const shot::CharacterSpec& spec,
                     render::SceneDescription& scene, bool animated = false,
                     const CharacterTextureFiles* textures = nullptr);

// Smooth vertex normals of a triangle mesh, each the area-weighted mean of its faces'.
std::vector<render::Vec3> areaWeightedNormals(const std::vector<render::Vec3>& positions,
                                              const std::vector<std::uint32_t>& indices);

}  // namespace orator::pipeline
