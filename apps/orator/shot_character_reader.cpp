// The `character:` section.
#include "face/face_model.h"
#include "face_file.h"
#include "remesh/scan_file_remeshing.h"
#include "shot_sections.h"

namespace orator::app {
namespace {

constexpr const char* kFaceForms =
    "expected a face: attributes {sex, age, weight}, Face Space coordinates {coordinates: [c1, c2, ...]} (cm), "
    "a scan {scan: PATH}, or the path of a face file";

void readFaceCoordinates(YamlFields& fields, const YAML::Node& node, rig::FaceDesignSpec& face) {
  if (!node.IsSequence() || node.size() == 0) {
    fields.report(node, "expected a list of Face Space coordinates [c1, c2, ...] in cm", "character.face.coordinates");
    return;
  }
  Eigen::VectorXd coordinates(Eigen::Index(node.size()));
  for (size_t k = 0; k < node.size(); ++k) {
    const auto v = fields.number(node[k], indexKey("character.face.coordinates", k), -1e6, 1e6);
    if (!v) return;
    coordinates(Eigen::Index(k)) = *v;
  }
  if (const auto problem = rig::defaultFaceModel().checkGivenCoordinates(coordinates)) {
    const bool one = problem->index >= 0;
    fields.report(one ? node[size_t(problem->index)] : node, problem->message,
                  one ? indexKey("character.face.coordinates", size_t(problem->index)) : "character.face.coordinates");
    return;
  }
  face.coordinates = coordinates;
}

// §III-B: a scanned face, remeshed now, so that a scan the tool cannot fit stops the shot at
// validation. Its problems are reported at the `scan` key.
void readScannedFace(ShotContext& context, const YAML::Node& node, CharacterSpec& character) {
  const auto scan = context.fields.text(node, "character.face.scan");
  if (!scan) return;
  const std::filesystem::path path = context.resolve(*scan);
  try {
    static const rig::HeadTemplate head = rig::makeHeadTemplate();
    character.scanned_skin = rig::remeshScanFile(path, head).result.skinInTemplateFrame();
    character.scan = path;
  } catch (const rig::ScanRemeshingError& e) {
    context.fields.report(node, e.what(), "character.face.scan");
  }
}

// §IV-A: a face designed by attributes or by coordinates (or both: face_design_spec.h).
std::optional<rig::FaceDesignSpec> readFaceMap(YamlFields& fields, const YAML::Node& node) {
  if (!fields.checkMap(node, "character.face", {"sex", "age", "weight", "coordinates", "scan"}, {}))
    return std::nullopt;
  rig::FaceDesignSpec face;
  if (node["sex"])
    if (auto v = fields.number(node["sex"], "character.face.sex", 0, 1)) face.sex = float(*v);
  if (node["age"])
    if (auto v = fields.number(node["age"], "character.face.age", rig::kMinAge, rig::kMaxAge)) face.age = float(*v);
  if (node["weight"])
    if (auto v = fields.number(node["weight"], "character.face.weight", 0, 1)) face.weight = float(*v);
  if (node["coordinates"]) readFaceCoordinates(fields, node["coordinates"], face);
  return face;
}

// A face file: its own problems are located in it, and listed with the shot's.
std::optional<rig::FaceDesignSpec> readFaceFileReference(ShotContext& context, const YAML::Node& node,
                                                    CharacterSpec& character) {
  const std::filesystem::path path = context.resolve(node.Scalar());
  if (!std::filesystem::is_regular_file(path)) {
    context.fields.report(node, "face file '" + node.Scalar() + "' not found (" + path.string() + ")",
                          "character.face");
    return std::nullopt;
  }
  try {
    rig::FaceDesignSpec face;
    face.coordinates = readFaceFile(path, rig::defaultFaceModel()).coordinates;
    character.face_file = path;
    return face;
  } catch (const ShotValidationError& e) {
    auto& issues = context.fields.issues();
    issues.insert(issues.end(), e.issues().begin(), e.issues().end());
    return std::nullopt;
  }
}

}  // namespace

void readCharacterSection(ShotContext& context, const YAML::Node& node, Shot& shot) {
  YamlFields& fields = context.fields;
  if (!fields.checkMap(node, "character", {"head", "face", "position", "subdivision", "skin_color", "iris_color"},
                       {"head"}))
    return;
  CharacterSpec character;
  if (auto head = fields.text(node["head"], "character.head"); head && *head != "template")
    fields.report(node["head"], "unknown head '" + *head + "' (expected template: the generic head template)",
                  "character.head");
  if (const YAML::Node face = node["face"]) {
    if (face.IsMap() && face["scan"] && face.size() > 1)
      fields.report(face, "a scanned face takes no other keys (sex, age, weight, coordinates design a face instead)",
                    "character.face");
    else if (face.IsMap() && face["scan"])
      readScannedFace(context, face["scan"], character);
    else if (face.IsMap())
      character.face = readFaceMap(fields, face);
    else if (face.IsScalar() && !face.Scalar().empty())
      character.face = readFaceFileReference(context, face, character);
    else
      fields.report(face, kFaceForms, "character.face");
  }
  if (node["position"])
    if (auto v = fields.vector3(node["position"], "character.position")) character.position = *v;
  if (node["subdivision"])
    if (auto v = fields.integer(node["subdivision"], "character.subdivision", 0, 4))
      character.subdivision_level = int(*v);
  if (node["skin_color"])
    if (auto v = fields.color(node["skin_color"], "character.skin_color", 1.0)) character.skin_color = *v;
  if (node["iris_color"])
    if (auto v = fields.color(node["iris_color"], "character.iris_color", 1.0)) character.iris_color = *v;
  shot.character = character;
}

}  // namespace orator::app
