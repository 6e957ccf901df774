// The synthetic population's scans (issue 4, item 2). The repo ships no scans, so each
// synthetic person (face/population.h) is posed in a simulated scanner (mesh_scanning.h): the
// skin with a synthetic colour texture (skin tone, lips, brows), and the eyeballs placed on
// that skin with sclera, iris and pupil, because a scanner sees the eyes and the Remeshing
// Tool finds the pupils (3.5, 3.6) in the texture. The person's ground-truth skin and feature
// points are kept in the scanner frame, so fitting error can be measured.
#pragma once

#include "face/population.h"
#include "scan/cylindrical_scan.h"
#include "scan/mesh_scanning.h"
#include "template/head_template.h"

#include <Eigen/Geometry>
#include <map>
#include <string>

namespace orator::rig {

// Where the person stands in the scanner: template frame → scanner frame, rigid.
struct ScanPose {
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
  Eigen::Vector3f apply(const Eigen::Vector3f& p) const { return rotation * p + translation; }
};

// A person does not stand exactly on the axis: up to ~6° of turn and ~4° of tilt and roll, and
// ~1 cm of offset, drawn deterministically from the seed.
ScanPose randomScanPose(std::uint64_t seed);

struct SyntheticScan {
  CylindricalScan scan;
  ScanPose pose;
  // Ground truth, in the scanner frame: the person's skin (template topology) and every
  // feature point of the template, plus "3.5" and "3.6" as the pupil centres on the eyeballs.
  std::vector<Eigen::Vector3f> truthSkin;
  std::map<std::string, Eigen::Vector3f> truthFeatures;
};

SyntheticScan scanSyntheticPerson(const SyntheticPerson& person, const HeadTemplate& head, const ScanPose& pose,
                                  const ScannerSettings& settings = {});

}  // namespace orator::rig
