#include "character_visemes.h"

#include "face/face_model.h"

namespace orator::app {

CharacterVisemes characterVisemes(const CharacterSpec& character, const rig::RigModel& model) {
  const rig::FaceModel& faces = rig::defaultFaceModel();
  CharacterVisemes result;
  if (character.face)
    result.faceCoordinates = faces.coordinatesFor(*character.face);
  else if (character.scanned_skin)
    result.faceCoordinates = faces.space().coordinates(*character.scanned_skin);
  else
    result.faceCoordinates = Eigen::VectorXd::Zero(faces.space().componentCount());
  result.faceWeights = faces.project(result.faceCoordinates).weights;
  result.visemes = model.visemesFor(result.faceWeights);
  return result;
}

}  // namespace orator::app
