// `orator face project FACE`: a face's reference weights and residual (§IV-C, eq. 1) in the
// default Face Space. FACE is a face file (`orator face design`) or an OBJ in the template's
// topology, whose skin is first projected into Face Space (§IV-A).
//
//   orator face project FACE [--json]
#include <cmath>
#include <iostream>

#include "exit_status.h"
#include "face_commands.h"
#include "face_file.h"
#include "face_head_obj.h"
#include "face_projection_report.h"

namespace orator::app {
namespace {

struct ProjectRequest {
  std::string face;
  bool json = false;
};

FaceReport reportFor(const rig::FaceModel& model, const std::filesystem::path& face) {
  if (face.extension() == ".obj") {
    const rig::Shape skin = readSkinFromObj(face, rig::makeHeadTemplate());
    FaceReport report = makeFaceReport(model, face.string(), model.space().coordinates(skin));
    // Orthonormal components: the mesh distance from its reconstruction is the distance from Face Space.
    const rig::Shape projected = model.space().reconstruct(report.coordinates);
    double squared = 0;
    for (size_t i = 0; i < skin.size(); ++i) squared += (skin[i] - projected[i]).cast<double>().squaredNorm();
    report.distance_from_face_space_cm = std::sqrt(squared);
    return report;
  }
  const FaceFile file = readFaceFile(face, model);
  return {face.string(), file.coordinates, file.projection, std::nullopt};
}

int runProject(const ProjectRequest& request) {
  const rig::FaceModel& model = rig::defaultFaceModel();
  try {
    const FaceReport report = reportFor(model, request.face);
    if (request.json) {
      std::cout << formatReportJson(model, report);
    } else {
      std::cout << report.name << ": in the Face Space of " << model.identity().describe() << "\n"
                << formatCoordinateSummary(model, report.coordinates) << formatReferenceWeights(model, report);
    }
    return kExitSuccess;
  } catch (const ShotValidationError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const HeadObjError& e) {
    std::cerr << "orator face project: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "orator face project: " << e.what() << "\n";
    return kExitRenderFailure;
  }
}

}  // namespace

void addFaceProjectCommand(CLI::App& face, int& exit_status) {
  auto request = std::make_shared<ProjectRequest>();
  CLI::App* project =
      face.add_subcommand("project", "Print a face's weights on the ten reference faces (eq. 1) and the residual");
  project->add_option("face", request->face, "A face file (NAME.face.yaml) or an OBJ in the template's topology")
      ->required();
  project->add_flag("--json", request->json, "Print JSON instead of a table");
  project->callback([request, &exit_status] { exit_status = runProject(*request); });
}

}  // namespace orator::app
