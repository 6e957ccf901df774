// §V-B, last paragraph: "we can express the different, average visemes of our reference persons
// as points in a 'Viseme Space' ... The observed variance of the visemes is also stored, and
// yields an ellipsoidal volume around the points, where visemes could lie." Per person and per
// viseme (speech/viseme.h): the mean of its instances' IC coordinates, their covariance, and how
// many instances there were.
//
// An instance is one interval of the viseme in a take's timeline. In the frames it is a maximal
// run of consecutive frames carrying its label (two adjacent intervals of the same viseme are one
// articulation, and one run), and its point is the run's middle frame (the earlier of the middle
// two of an even run). Not every labelled frame, because:
// - the frames near an interval's ends are transitions, pulled towards the neighbouring visemes
//   (coarticulation: the dominance flanks of articulation_trajectory.h); their mean would shrink
//   every viseme towards its typical neighbours, and their spread is the spread of transitions;
// - long instances (vowels, the silences around a sentence) would outweigh short ones;
// - the 25 fps frames of one interval are strongly correlated, so counting them as samples would
//   overstate what the ellipsoid is known from.
// The middle frame is where the articulation comes closest to the viseme's target, so the
// ellipsoid measures how one instance of the viseme differs from the next: the variation the
// Animation Tool's attraction forces are inversely proportional to (§VII-A). Intervals shorter
// than a frame period may contain no frame; they are not seen.
//
// The covariance is the sample covariance (n − 1) of the instances' points. With one instance it
// is unknown and left zero; `instances` says so (personalised_visemes.h then leaves that person
// out of the ellipsoid).
#pragma once

#include "speech/viseme.h"
#include "visemes/capture_data.h"

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace orator::rig {

// A viseme as a point in Viseme Space (IC coordinates) and its uncertainty ellipsoid.
struct VisemePoint {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
};

using VisemeTable = std::array<VisemePoint, speech::kVisemeCount>;  // indexed by int(Viseme)

struct PersonVisemes {
  std::string name;  // the capture's name, "person_07"
  int person = -1;   // the synthetic population id, -1 for a real capture
  VisemeTable visemes;
  std::array<int, speech::kVisemeCount> instances{};
};

struct VisemeInstance {
  speech::Viseme viseme = speech::Viseme::Silence;
  size_t frame = 0;  // index into the capture's frames, takes concatenated in order
};

// The instances of every viseme in a capture, in frame order. Unlabelled frames belong to none.
std::vector<VisemeInstance> visemeInstances(const PersonCapture& capture);

// `coordinates`: the IC coordinates of every frame of the capture (k × frameCount(), takes
// concatenated in order). Throws std::invalid_argument if the sizes disagree or a viseme has no
// instance at all (its point would be unknown), naming the capture and the viseme.
PersonVisemes visemeStatistics(const PersonCapture& capture, const Eigen::MatrixXd& coordinates);

}  // namespace orator::rig
