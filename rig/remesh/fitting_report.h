// How well a remeshed skin fits a synthetic scan's ground truth (issue 4, item 3): the
// distance from each remeshed vertex to the person's true skin surface (its quads split into
// triangles, as the simulated scanner sees them), and the distance of each MPEG-4 feature point
// from its true position. Figures in millimetres; the scans are synthetic.
#pragma once

#include "template/head_template.h"

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace orator::rig {

struct DistanceSummary {
  double meanMm = 0, maxMm = 0;
  int count = 0;
};

struct FittingReport {
  DistanceSummary surface;                       // every skin vertex
  DistanceSummary surfaceOutsideCavities;        // without nostril_cavity, mouth_cavity, eye_socket vertices
  std::map<std::string, double> featureErrorMm;  // per MPEG-4 point found in both
  DistanceSummary features;
};

// Distance from each point to the nearest point of the triangulated quad mesh.
std::vector<double> distancesToSurface(const std::vector<Eigen::Vector3f>& points, const QuadMesh& surface);

// `remeshedFeatures`: the result's feature points (the skin vertices, and whatever the tool
// reports for points that are not skin vertices, such as the pupils 3.5 / 3.6), compared with
// `truthFeatures` wherever both name a point. `truthSkin` is in the template's topology.
FittingReport measureFitting(const HeadTemplate& head, const std::vector<Eigen::Vector3f>& remeshedSkin,
                             const std::map<std::string, Eigen::Vector3f>& remeshedFeatures,
                             const std::vector<Eigen::Vector3f>& truthSkin,
                             const std::map<std::string, Eigen::Vector3f>& truthFeatures);

// A few lines of text for the command line: the surface and feature figures, then the worst
// feature points.
std::string formatFittingReport(const FittingReport& report);

}  // namespace orator::rig
