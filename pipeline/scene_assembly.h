#pragma once
// Shot → the renderer's SceneDescription and RenderSettings: loads meshes and maps, makes the
// materials, carries camera and lights over, and adds the character's head.
#include <optional>

#include "pipeline/character.h"
#include "scene/frame_scene.h"
#include "shot/shot.h"

namespace orator::pipeline {

// The scene with the character (if any) at its neutral pose. Throws InputError locating each
// problem: a file that cannot be loaded (a mesh at its `mesh:` key, an environment map at its
// `map:` key), an unknown conductor preset. `textured`: the character's materials read its
// textures (character_textures.h, made on first use: about 15 s); false renders plain colours.
render::SceneDescription assembleScene(const shot::Shot& shot, const std::optional<Character>& character,
                                       bool textured = true);

// A shot's character resolved and its scene assembled, with the problems of both in one
// InputError. A check (ScanResolution::CheckFile, `orator validate`) makes no textures.
struct ShotScene {
  std::optional<Character> character;
  render::SceneDescription scene;
};
ShotScene loadShotScene(const shot::Shot& shot, ScanResolution scans);

// The scene ready to trace (subdivided, in the BVH). Throws InputError when the geometry is
// unusable, such as a non-manifold mesh marked for subdivision.
render::FrameScene prepareFrameScene(const shot::Shot& shot, const render::SceneDescription& scene);

// The shot's settings for one frame, with `threads` render threads (0: every core).
render::RenderSettings renderSettingsFor(const shot::Shot& shot, int frame, int threads);

}  // namespace orator::pipeline
