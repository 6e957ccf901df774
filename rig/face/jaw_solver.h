// Fig. 6: "the rotation angles are determined on the basis of the prescribed motion for the
// area surrounding MPEG-4 point 2.10". A point moving with the lower jaw has two degrees of
// freedom in the sagittal plane, as many as the two hinges, so a target there is reached
// exactly unless the joint limits forbid it. The least-squares pose within the limits is
// found in closed form: the global minimum over the box of limits is either an interior
// stationary point (an exact solution by the law of cosines about the ear hinge, or a pose
// with the jaw stretched fully out or folded in) or the minimum along one of the box's
// edges, where only one hinge turns and the best angle is explicit. All candidates are
// evaluated and the best kept, so the answer is deterministic and needs no starting guess.
#pragma once

#include "face/jaw_hinges.h"

namespace orator::rig {

struct JawSolution {
  JawPose pose;
  double residual = 0;           // cm, |reached − target|; includes any sideways (X) part
  bool clampedToLimits = false;  // no pose within the limits reaches the sagittal target
};

// The pose within the limits that brings `point` (on the lower jaw, neutral pose) closest
// to `target`. A target equal to the point gives the neutral pose exactly.
JawSolution solveJawPose(const JawHinges& hinges, const JawLimits& limits, const Eigen::Vector3d& point,
                         const Eigen::Vector3d& target);

}  // namespace orator::rig
