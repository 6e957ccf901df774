// A SYNTHETIC enamel albedo map in the teeth's UV layout (docs/head-template.md, "UVs": u one
// sixteenth per tooth across the arch, v from the gum line to the biting edge; texel
// convention of face/texture_image.h), linear Rec.709 reflectance, made by code: enamel
// (0.80, 0.76, 0.66) yellower towards the gum line, where the enamel is thin over the dentin,
// and greyer and bluer at the incisal edge of the front teeth, where it has no dentin behind
// it; each tooth a little different, with faint horizontal growth lines. Deterministic.
#pragma once

#include "face/texture_image.h"

#include <cstdint>

namespace orator::rig {

TextureImage teethMap(int width, int height, std::uint64_t seed = 16);

}  // namespace orator::rig
