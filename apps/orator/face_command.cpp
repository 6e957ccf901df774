// `orator face …`: the character-modelling tools of §IV (Face Space) and §III-B (remeshing).
#include "commands.h"
#include "face_commands.h"

namespace orator::app {

void addFaceCommand(CLI::App& app, int& exit_status) {
  CLI::App* face = app.add_subcommand("face", "Design faces in Face Space, project them onto the reference faces, remesh scans");
  face->require_subcommand(1);
  addFaceDesignCommand(*face, exit_status);
  addFaceProjectCommand(*face, exit_status);
  addFaceContactSheetCommand(*face, exit_status);
  addFaceScansCommand(*face, exit_status);
  addFaceRemeshCommand(*face, exit_status);
}

}  // namespace orator::app
