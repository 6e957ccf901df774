// The colours of a synthetic person, as a scanner's camera records them (linear Rec.709
// reflectance): a skin tone between light and dark (a melanin-like blend) with a little
// individual redness, redder lips, darker brows and hair, and an iris colour. Synthetic: drawn
// from the person's id, the same on every machine. The region colours blend across the faces
// around each vertex, so the texture has no hard edges except where real faces have them.
#pragma once

#include "face/population.h"
#include "template/head_template.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace orator::rig {

struct SkinTexture {
  Eigen::Vector3f skin, lips, hair, iris;

  Eigen::Vector3f regionColor(SkinRegion region) const;
  // One colour per skin vertex: the mean of its faces' region colours, with a ±3 % mottle.
  std::vector<Eigen::Vector3f> vertexColors(const HeadTemplate& head, int mottleSeed = 0) const;
  // "sclera", "iris" or "pupil".
  Eigen::Vector3f eyeColor(const std::string& group) const;
};

SkinTexture syntheticSkinTexture(const SyntheticPerson& person);

}  // namespace orator::rig
