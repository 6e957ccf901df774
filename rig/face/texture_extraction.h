// §IV-A, the texture half of Face Space needs every face's texture in one layout: the scan's
// colour, resampled into the template's UV layout through the remeshed skin. Each texel is a
// point of a skin face (by its UVs); that point's position on the remeshed skin gives its
// (θ, y) in the scan, where the colour is looked up. Texels the scan did not see (holes,
// cavities) and texels outside the UV charts are filled from their neighbours, so every
// texture is complete and comparable texel by texel.
#pragma once

#include "face/texture_image.h"
#include "scan/cylindrical_scan.h"
#include "template/head_template.h"

namespace orator::rig {

struct ExtractedTexture {
  TextureImage texture;
  float coverage = 0;  // fraction of the charts' texels the scan saw
};

// `skin`: the template's topology and UVs with the remeshed positions, in the scan's frame.
ExtractedTexture extractSkinTexture(const QuadMesh& skin, const CylindricalScan& scan, int size = 128);

}  // namespace orator::rig
