#pragma once
// The shot's character made real (§III, §IV): its face resolved from the shot's reference
// (shot/shot.h, FaceSpec) — designed in the default Face Space, read from a face file, or a scan
// put through the Remeshing Tool — as a skin in the template's topology and frame, with its
// Face Space coordinates, by which its visemes are personalised (§IV-C, §V-C).
#include <Eigen/Core>
#include <optional>

#include "face/texture_image.h"
#include "shot/shot.h"
#include "template/head_template.h"

namespace orator::pipeline {

struct Character {
  shot::CharacterSpec spec;
  rig::Shape skin;                  // neutral, in the template's frame (spec.position not applied)
  Eigen::VectorXd faceCoordinates;  // in the default Face Space; 0 for the bare template
  // The face's own colour in the template's UVs (a remeshed scan's extracted texture), or none:
  // the shot's skin colour then stands for it (character_textures.h).
  std::optional<rig::TextureImage> faceTexture;
};

// How far to take a scanned face: a render remeshes it; `orator validate` only checks that the
// file is there and of a scan format, and stands the template's skin in for it.
enum class ScanResolution { Remesh, CheckFile };

// The generic head template, made once per process.
const rig::HeadTemplate& headTemplate();

// The shot's character, or none. Throws InputError with every problem found, each at its place
// in the shot or the face file: coordinates beyond Face Space, an age outside its population's
// range, a bad face file, a scan the Remeshing Tool cannot fit.
std::optional<Character> resolveCharacter(const shot::Shot& shot, ScanResolution scans);

}  // namespace orator::pipeline
