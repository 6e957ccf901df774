#pragma once
// The population contact sheet: every face of a synthetic population (rig/face/population.h)
// rendered in a grid under a shot's lights and character materials (scenes/hello.yaml's studio
// rig by default), from the sheet's own front three-quarter view, each tile labelled with the
// person's id and "ref" for the ten reference faces of §IV-C.
#include <functional>

#include "face/face_model.h"
#include "film/film.h"
#include "shot.h"

namespace orator::app {

struct ContactSheetRequest {
  int tile = 160;   // pixels, square
  int spp = 16;     // samples per pixel
  int columns = 0;  // 0: about 4:3
  int threads = 0;  // 0: every core
};

struct ContactSheetLayout {
  int columns = 0, rows = 0;
};
ContactSheetLayout contactSheetLayout(int faces, int columns);

// A portrait of a head at the origin (its pupils), turned 30° to show its left cheek, as in the
// default shot, with a 135 mm lens that fills a square tile with the head.
render::Camera contactSheetCamera();

// Called after each face with its 0-based position on the sheet and the seconds it took.
using ContactSheetProgress = std::function<void(size_t index, const rig::SyntheticPerson& person, double seconds)>;

// The sheet in scene-linear RGBA, labelled. `look` gives the lights, environment, objects,
// background and the character's materials (its face and camera are replaced). Throws
// ShotValidationError for unusable geometry, std::runtime_error when the labels cannot be drawn.
render::Film renderContactSheet(const Shot& look, const rig::FaceModel& model, const ContactSheetRequest& request,
                                const ContactSheetProgress& progress);

}  // namespace orator::app
