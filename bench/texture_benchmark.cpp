// The character textures' generation time (issue 16, part 4): each SYNTHETIC map of the default
// character made in memory at its default size, on one thread and on `--threads`, then all of
// them written through pipeline::characterTextures (tiled, MIP-mapped EXR) into `--out`, with
// the files' sizes. The machine is shared: compare the figures of one run.
//
//   build/bench/texture_benchmark [--out DIR] [--threads N]
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <functional>

#include "pipeline/character_textures.h"
#include "synthetic/procedural_eye_maps.h"
#include "synthetic/procedural_teeth_map.h"

using namespace orator;

namespace {

double seconds(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Times the procedural character textures");
  std::string out = "texture_benchmark_out";
  int threads = 2;
  app.add_option("--out", out, "Folder for the EXR files (made if missing; existing files are reused)");
  app.add_option("--threads", threads, "Threads for the parallel timings")->check(CLI::Range(1, 256));
  CLI11_PARSE(app, argc, argv);

  const rig::HeadTemplate& head = pipeline::headTemplate();
  pipeline::Character character;
  character.spec = shot::CharacterSpec{};
  const rig::SkinMapSpec spec = pipeline::skinMapSpecOf(character);
  const pipeline::CharacterTextureSizes sizes;
  std::printf("map              size   1 thread   %d threads\n", threads);
  auto row = [&](const char* name, int size, const std::function<void(int)>& make) {
    const double one = seconds([&] { make(1); }), many = seconds([&] { make(threads); });
    std::printf("%-14s %6d %8.2f s %10.2f s\n", name, size, one, many);
  };
  row("skin albedo", sizes.skin, [&](int t) { rig::skinAlbedoMap(head, spec, sizes.skin, t); });
  row("skin normal", sizes.skin, [&](int t) { rig::skinNormalMap(head, spec, sizes.skin, t); });
  row("skin roughness", sizes.skin_scalar, [&](int t) { rig::skinRoughnessMap(head, spec, sizes.skin_scalar, t); });
  row("skin specular", sizes.skin_scalar, [&](int t) { rig::skinSpecularMap(head, spec, sizes.skin_scalar, t); });
  row("iris", sizes.eye, [&](int) { rig::irisMap(character.spec.iris_color, sizes.eye); });
  row("sclera", sizes.eye, [&](int) { rig::scleraMap(sizes.eye); });
  row("teeth", sizes.teeth, [&](int) { rig::teethMap(sizes.teeth, sizes.teeth / 4); });

  pipeline::CharacterTextureFiles files;
  const double writing = seconds([&] { files = pipeline::characterTextures(character, out, sizes, threads); });
  std::printf("characterTextures (made or reused, written): %.2f s\n", writing);
  for (const auto& path : {files.skin_albedo, files.skin_roughness, files.skin_specular, files.skin_normal, files.iris,
                           files.sclera, files.teeth})
    std::printf("  %s  %.2f MiB\n", path.string().c_str(), double(std::filesystem::file_size(path)) / (1 << 20));
  return 0;
}
