// SYNTHETIC eye maps in the eyeballs' polar layout (template/eye_uv_layout.h; texel convention
// of face/texture_image.h), linear Rec.709 reflectance, made by code. Deterministic.
//
// - iris: the pupil (reflectance 0.01); the iris colour with a dark pigment ruff at the
//   pupil's edge, a lighter wavy collarette about 45 % of the way out, radial fibres, darker
//   crypts in the ciliary zone, and a darker limbal ring at its edge. Texels beyond the iris
//   repeat the limbal ring's colour, so filtering at the limbus pulls in no sclera.
// - sclera: off-white, yellower and pinker towards the canthi, with fine red veins that grow
//   denser and wider from the limbus towards the corners (φ = 0 and π).
#pragma once

#include "face/texture_image.h"

#include <Eigen/Core>
#include <cstdint>

namespace orator::rig {

TextureImage irisMap(const Eigen::Vector3f& irisColor, int size, std::uint64_t seed = 16);
TextureImage scleraMap(int size, std::uint64_t seed = 16);

}  // namespace orator::rig
