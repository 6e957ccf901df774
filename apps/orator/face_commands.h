#pragma once
// The subcommands of `orator face` (Face Space, §IV), each in its own face_*_command.cpp, added
// to the `face` group by face_command.cpp.
#include <CLI/CLI.hpp>

namespace orator::app {

void addFaceDesignCommand(CLI::App& face, int& exit_status);
void addFaceProjectCommand(CLI::App& face, int& exit_status);
void addFaceContactSheetCommand(CLI::App& face, int& exit_status);
void addFaceRemeshCommand(CLI::App& face, int& exit_status);
void addFaceScansCommand(CLI::App& face, int& exit_status);

}  // namespace orator::app
