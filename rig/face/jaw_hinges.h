// §IV-B, Fig. 6: the jaw as "two hinge joints in hierarchical disposition". The lower jaw is
// pushed forward as the mouth opens (rolling and gliding), so the translation at the chin
// depends on the amount of rotation. Both hinges turn about axes parallel to X (the jaw
// opens in the sagittal plane):
// - the ear hinge, the temporomandibular joint: in front of and below the ear canal, placed
//   from the ears' points 10.1 – 10.10. The jaw rolls about it, the condyle turning in its
//   socket.
// - the ramus hinge: halfway down the ramus towards the jaw angles 2.13 / 2.14, near the
//   mandibular foramen, the classical centre of the opening rotation. It lies below and a
//   little behind the ear hinge, so turning about it carries the condyle, and the ear hinge
//   with it, forward and down: the glide along the articular eminence.
// The ramus hinge is the outer joint, fixed to the skull, and the ear hinge hangs from it:
// the condyle's path (an arc about the ramus hinge) then depends on the glide alone, as the
// eminence it runs on is part of the skull.
// Centimetres, in the head's frame (head_template.h); angles in radians.
#pragma once

#include "face/face_space.h"

#include <Eigen/Geometry>
#include <map>
#include <string>

namespace orator::rig {

// Positive angles open the mouth: the chin swings down and back about each hinge.
struct JawPose {
  double earHinge = 0;    // rolling about the temporomandibular joint
  double ramusHinge = 0;  // gliding: the rotation about the ramus hinge
};

// Both angles range from 0, the closed neutral pose (closing further would drive the lower
// incisors into the upper ones), to these maxima. At the corner of the limits the defaults
// open the template's incisors by 36 mm (the 35 – 40 mm of a physiological maximum; the
// template's incisors are 8.6 cm from the ear hinge) and glide the condyle 14 mm forward and
// down, 34° below the horizontal (physiologically 10 – 20 mm along the eminence).
struct JawLimits {
  double maxEarHinge = 0.30;
  double maxRamusHinge = 0.40;
};

struct JawHinges {
  Eigen::Vector3d ear;    // on the ear hinge's axis in the neutral pose (x: between the ears)
  Eigen::Vector3d ramus;  // on the ramus hinge's axis

  // The rigid motion of the lower jaw: the ear hinge turns the jaw first, then the ramus
  // hinge turns the jaw together with the ear hinge. Pose zero is the identity.
  Eigen::Isometry3d transform(const JawPose& pose) const;
};

// The hinges of the face with these skin positions, from its own feature points (names →
// vertices, as HeadTemplate::featurePoints), so they follow the face's size and shape.
JawHinges placeJawHinges(const std::map<std::string, int>& featurePoints, const Shape& skin);

}  // namespace orator::rig
