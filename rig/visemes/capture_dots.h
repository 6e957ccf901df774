// §V-A, Fig. 9: "116 black dots were drawn on the faces of the reference persons ... placed
// close to interesting structures", and their relation to the internal topology was fixed on
// the neutral face. Here each dot is a vertex of the head template's skin, so the same dot
// sits on the same vertex of every face in the template's topology.
//
// The sites follow Fig. 9: dense on and around the lips (both vermilions, the contact lines
// just outside the lip seam, the borders, the corners and the skin around them), the philtrum,
// the nose wings, the nasolabial folds, the cheeks, the chin and labiomental fold, and the jaw
// line. They are symmetric about X = 0: midline dots once, the others in left/right pairs.
// docs/viseme-space.md lists them.
#pragma once

#include "template/head_template.h"

#include <string>
#include <vector>

namespace orator::rig {

inline constexpr int kCaptureDotCount = 116;

struct CaptureDot {
  std::string name;  // "<group>_m" on the midline, "<group>_l<k>" / "<group>_r<k>" on the
                     // character's left (+X) / right; e.g. lip_upper_m, cheek_l3
  int vertex = -1;   // skin vertex of the template
};

// Deterministic: the same 116 sites, in the same order, on every call. Each is snapped to the
// nearest visible skin vertex (not on the mouth or nostril cavities, front of the head) to a
// position on the template given in centimetres, then mirrored.
std::vector<CaptureDot> captureDotSites(const HeadTemplate& head);

std::vector<int> dotVertices(const std::vector<CaptureDot>& dots);

}  // namespace orator::rig
