#include "pipeline/character.h"

#include <sstream>

#include "face/face_file.h"
#include "face/texture_extraction.h"
#include "remesh/scan_file_remeshing.h"
#include "scan/scan_loading.h"
#include "synthetic/synthetic_face_model.h"

namespace orator::pipeline {
namespace {

using shot::FaceSpec;

// §IV-A: a face asked for by attributes, coordinates or both; every problem at its place.
Eigen::VectorXd designedCoordinates(const FaceSpec& face, const rig::FaceModel& model,
                                    std::vector<LocatedIssue>& issues) {
  rig::FaceDesignSpec design;
  design.sex = face.sex;
  design.weight = face.weight;
  if (face.age && (*face.age < rig::kMinAge || *face.age > rig::kMaxAge)) {
    std::ostringstream why;
    why << "age " << *face.age << " is outside Face Space's population (" << rig::kMinAge << " to " << rig::kMaxAge
        << " years)";
    issues.push_back({face.age_location, why.str(), face.key_path + ".age"});
  } else {
    design.age = face.age;
  }
  if (face.coordinates) {
    const Eigen::VectorXd given =
        Eigen::Map<const Eigen::VectorXd>(face.coordinates->data(), Eigen::Index(face.coordinates->size()));
    if (const auto problem = model.checkGivenCoordinates(given)) {
      const bool one = problem->index >= 0 && size_t(problem->index) < face.coordinate_locations.size();
      const std::string key = face.key_path + ".coordinates";
      issues.push_back({one ? face.coordinate_locations[size_t(problem->index)] : face.coordinates_location,
                        problem->message, one ? key + "[" + std::to_string(problem->index) + "]" : key});
      return Eigen::VectorXd::Zero(model.space().componentCount());
    }
    design.coordinates = given;
  }
  return model.coordinatesFor(design);
}

// The scan's colour resampled into the template's UVs at this many texels a side: the size
// `orator face remesh` writes.
constexpr int kScanTextureSize = 256;

// §III-B: the scan remeshed into the template's topology and frame, and its texture (§IV-A,
// texture_extraction.h) through the remeshed skin in the scan's frame.
void remeshScan(const FaceSpec& face, Character& character) {
  try {
    const rig::RemeshedScanFile remeshed = rig::remeshScanFile(face.file, headTemplate());
    character.skin = remeshed.result.skinInTemplateFrame();
    rig::QuadMesh scannerSkin = headTemplate().skin;
    scannerSkin.positions = remeshed.result.skin;
    character.faceTexture = rig::extractSkinTexture(scannerSkin, remeshed.scan, kScanTextureSize).texture;
  } catch (const InputError& e) {
    throw InputError(face.location, e.what(), face.key_path);
  }
}

}  // namespace

const rig::HeadTemplate& headTemplate() {
  static const rig::HeadTemplate head = rig::makeHeadTemplate();
  return head;
}

std::optional<Character> resolveCharacter(const shot::Shot& shot, ScanResolution scans) {
  if (!shot.character) return std::nullopt;
  const rig::FaceModel& model = rig::defaultFaceModel();
  Character character;
  character.spec = *shot.character;
  character.skin = headTemplate().skin.positions;
  character.faceCoordinates = Eigen::VectorXd::Zero(model.space().componentCount());
  if (!shot.character->face) return character;

  const FaceSpec& face = *shot.character->face;
  std::vector<LocatedIssue> issues;
  switch (face.source) {
    case FaceSpec::Source::Design:
      character.faceCoordinates = designedCoordinates(face, model, issues);
      character.skin = model.space().reconstruct(character.faceCoordinates);
      break;
    case FaceSpec::Source::File:
      try {
        character.faceCoordinates = rig::readFaceFile(face.file, model).coordinates;
        character.skin = model.space().reconstruct(character.faceCoordinates);
      } catch (const InputError& e) {
        issues.insert(issues.end(), e.issues().begin(), e.issues().end());
      }
      break;
    case FaceSpec::Source::Scan:
      if (!rig::isScanFormat(face.file)) {
        issues.push_back({face.location, rig::unknownScanFormatMessage(face.file), face.key_path});
      } else if (scans == ScanResolution::Remesh) {
        remeshScan(face, character);
        character.faceCoordinates = model.space().coordinates(character.skin);
      }
      break;
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  return character;
}

}  // namespace orator::pipeline
