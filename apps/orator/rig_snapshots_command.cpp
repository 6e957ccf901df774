// `orator rig snapshots -o DIR`: Fig. 10, the first principal components and the independent
// components of Viseme Space at −2σ, the mean and +2σ (rig_snapshots.h), written as
// DIR/viseme_space_pcs.png and DIR/viseme_space_ics.png through the look shot's OCIO display
// transform. The model is the cached one (built first if missing) or --model FILE. SYNTHETIC.
//
//   orator rig snapshots -o DIR [--model FILE] [--pcs 3] [--ics 6] [--tile 240] [--spp 32]
//                        [--shot LOOK.yaml] [--threads N] [--quiet]
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "exit_status.h"
#include "rig_commands.h"
#include "rig_model_cache.h"
#include "rig_snapshots.h"
#include "shot_outputs.h"
#include "visemes/rig_model_io.h"

namespace orator::app {
namespace {

struct SnapshotsOptions {
  std::string out;
  std::string model;
  int pcs = 3, ics = 6;
  std::string look_shot = ORATOR_DEFAULT_LOOK_SHOT;
  bool quiet = false;
  SnapshotRequest request;
};

int runSnapshots(const SnapshotsOptions& options) {
  Shot look;
  std::unique_ptr<render::DisplayPreviewWriter> writer;
  rig::RigModel model;
  try {
    look = readShot(options.look_shot);
    writer = std::make_unique<render::DisplayPreviewWriter>(
        render::DisplayTransform{ocioConfigPath(), look.output.display, look.output.view});
    model = loadOrBuildRigModel(options.model, options.quiet ? nullptr : &std::cout);
  } catch (const ShotValidationError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const rig::RigModelFileError& e) {
    std::cerr << "orator rig snapshots: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "orator rig snapshots: " << e.what() << "\n";
    return kExitRenderFailure;
  }
  try {
    const std::filesystem::path folder = options.out;
    std::filesystem::create_directories(folder);
    const std::pair<const char*, std::vector<SnapshotRow>> sheets[] = {
        {"viseme_space_pcs.png", principalComponentRows(model, options.pcs)},
        {"viseme_space_ics.png", independentComponentRows(model, options.ics)}};
    for (const auto& [name, rows] : sheets) {
      if (rows.empty()) continue;
      const render::Film sheet =
          renderSnapshotSheet(look, model, rows, options.request, [&](size_t done, size_t total) {
            if (options.quiet) return;
            std::printf("Progress: %zu%% (%s, tile %zu/%zu)\n", 100 * done / total, name, done, total);
            std::fflush(stdout);
          });
      writer->write(folder / name, sheet);
      if (!options.quiet)
        std::printf("wrote %s (%dx%d)\n", (folder / name).string().c_str(), sheet.width, sheet.height);
    }
    return kExitSuccess;
  } catch (const ShotValidationError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "orator rig snapshots: " << e.what() << "\n";
    return kExitRenderFailure;
  }
}

}  // namespace

void addRigSnapshotsCommand(CLI::App& rig, int& exit_status) {
  auto options = std::make_shared<SnapshotsOptions>();
  CLI::App* snapshots = rig.add_subcommand(
      "snapshots", "Render the first PCs and the ICs of Viseme Space at -2, 0 and +2 standard deviations (Fig. 10)");
  snapshots->add_option("-o,--out", options->out, "Output folder")->required();
  snapshots->add_option("--model", options->model, "Rig model file (default: the cached model, built if missing)");
  snapshots->add_option("--pcs", options->pcs, "Principal components to show")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  snapshots->add_option("--ics", options->ics, "Independent components to show")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  snapshots->add_option("--tile", options->request.tile, "Tile size in pixels")
      ->check(CLI::Range(16, 2048))
      ->capture_default_str();
  snapshots->add_option("--spp", options->request.spp, "Samples per pixel")
      ->check(CLI::Range(1, 1 << 16))
      ->capture_default_str();
  snapshots->add_option("--shot", options->look_shot, "Shot whose lights, environment and character materials to use")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  snapshots->add_option("--threads", options->request.threads, "Render threads; 0 uses every core")
      ->check(CLI::Range(0, 4096));
  snapshots->add_flag("--quiet", options->quiet, "Print errors only");
  snapshots->callback([options, &exit_status] { exit_status = runSnapshots(*options); });
}

}  // namespace orator::app
