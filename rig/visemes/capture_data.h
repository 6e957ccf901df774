// One person's speech capture (§V-A), as the Viseme Space chain consumes it, whether it comes
// from the synthetic corpus (capture_corpus.h) or from files of a real capture (capture_io.h):
// the neutral face in the template's topology, the dot sites on it, and takes of frames, each
// frame the 3-D positions of the dots (in the neutral face's frame, cm) with, where known, its
// viseme label and the ground-truth articulation.
#pragma once

#include "face/face_space.h"
#include "speech/viseme.h"
#include "visemes/articulation_parameters.h"
#include "visemes/capture_dots.h"

#include <optional>
#include <string>
#include <vector>

namespace orator::rig {

struct CaptureFrame {
  double time = 0;                       // s from the start of the take
  std::vector<Eigen::Vector3f> dots;     // one per dot site, cm
  std::optional<speech::Viseme> viseme;  // the timeline's viseme at `time`, if labelled
  std::optional<Articulation> truth;     // the articulation that made the frame (synthetic only)
};

struct CaptureTake {
  std::string text;  // what was read; may be empty
  std::vector<CaptureFrame> frames;
};

struct PersonCapture {
  std::string name;  // "person_07"
  int person = -1;   // the id in the synthetic population, -1 for anyone else
  bool synthetic = false;
  double fps = 25;    // frames per second of every take
  Shape neutralSkin;  // the template's topology, mouth closed
  std::vector<CaptureDot> dots;
  std::vector<CaptureTake> takes;

  // The dots on the neutral skin: the positions every frame's dots are displacements from.
  std::vector<Eigen::Vector3f> neutralDots() const {
    std::vector<Eigen::Vector3f> positions;
    for (const CaptureDot& dot : dots) positions.push_back(neutralSkin[size_t(dot.vertex)]);
    return positions;
  }
  size_t frameCount() const {
    size_t n = 0;
    for (const CaptureTake& take : takes) n += take.frames.size();
    return n;
  }
};

}  // namespace orator::rig
