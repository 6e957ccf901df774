// §IV-B: how much of the lower jaw's motion each skin vertex follows. 1 on the mandible (the
// chin, the lower lip and the lower chain of the lip seam, the body of the jaw), 0 on the
// upper face and the skull (the upper lip and the upper chain of the seam, nose, eyes,
// brows, forehead, ears, the skull above the ear hinge, the nape) and on the neck below the
// throat; in between, across the cheeks, the ramus, the mouth corners and the skin under the
// chin, the harmonic interpolation of those values on the skin's edge graph: smooth, within
// [0, 1], with no bumps of its own. The two chains of the lip seam are different vertices,
// so the lower lip can follow the jaw fully while the upper lip stays.
//
// Everything is chosen from the template's regions and lip seam, the ear hinge, and this
// face's own feature points (see JawLandmarks in the .cpp), so the weights fit any face in
// the template's topology.
#pragma once

#include "face/face_space.h"
#include "face/jaw_hinges.h"
#include "template/head_template.h"

#include <vector>

namespace orator::rig {

// One weight per skin vertex. `rigid` lists further vertices that must follow the jaw fully
// (the JawRig's chin area, whose motion drives the solve).
std::vector<float> jawSkinWeights(const HeadTemplate& head, const Shape& skin, const JawHinges& hinges,
                                  const std::vector<int>& rigid);

}  // namespace orator::rig
