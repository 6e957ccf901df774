#pragma once
// The character's material textures as files the renderer reads through OpenImageIO's
// TextureSystem: SYNTHETIC maps made by code (rig/synthetic/procedural_skin_maps.h,
// procedural_eye_maps.h), written as tiled (64 × 64), MIP-mapped, half-float EXR by
// ImageBufAlgo::make_texture (the library form of maketx), to a temporary name and renamed.
//
// They live in the rig model's cache folder (rig_model_cache.h), under textures/, one file per
// map and set of inputs, named by a fingerprint of everything the map is a function of
// (the generator's version, the size, the colours, the face's texture, the seed):
// skin_albedo_<16 hex digits>.exr, and likewise skin_roughness_, skin_specular_, skin_normal_,
// iris_, sclera_, teeth_. A file already there is reused, not made again.
//
// Colour spaces (the names of renderer/color/orator.ocio; EXR does not record them, so the map's
// name says which): the albedo, iris, sclera and teeth maps are "Linear Rec.709 (sRGB)" reflectance;
// roughness (GGX perceptual roughness), specular (a weight
// 0–1) and normal (tangent space: x along increasing u, y along increasing v, z the outward
// normal, stored as n · 0.5 + 0.5) are "Raw". The skin maps are in the head template's UV
// layout (docs/head-template.md, "UVs"), the eye maps in the eyeballs' polar one
// (rig/template/eye_uv_layout.h), the teeth's in theirs (one sixteenth of u per tooth, v from
// the gum line to the biting edge).
#include <filesystem>

#include "pipeline/character.h"
#include "synthetic/procedural_skin_maps.h"

namespace orator::pipeline {

struct CharacterTextureFiles {
  std::filesystem::path skin_albedo, skin_roughness, skin_specular, skin_normal, iris, sclera, teeth;
};

struct CharacterTextureSizes {
  int skin = 2048;         // albedo and normal
  int skin_scalar = 1024;  // roughness and specular
  int eye = 1024;          // iris and sclera
  int teeth = 512;         // the teeth's map is teeth × teeth / 4
};

// rigModelCacheFolder() / "textures".
std::filesystem::path characterTextureFolder();

// What the skin maps of the character are made from: its skin colour, or its face's texture
// when it has one (Character::faceTexture), and a beard shadow from the designed face's sex.
rig::SkinMapSpec skinMapSpecOf(const Character& character);

// The character's texture files in `folder` (created if missing), made now unless already
// there, on `threads` (0: every core; the texels do not depend on it). Throws
// std::runtime_error naming the folder or the file that cannot be written.
CharacterTextureFiles characterTextures(const Character& character,
                                        const std::filesystem::path& folder = characterTextureFolder(),
                                        const CharacterTextureSizes& sizes = {}, int threads = 0);

}  // namespace orator::pipeline
