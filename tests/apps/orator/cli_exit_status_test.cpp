#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <sys/stat.h>

#include "support/orator_process.h"
#include "support/shot_fixture.h"
#include "support/temp_folder.h"

using namespace orator::test;

TEST_CASE("cli: --version prints the version and exits 0", "[cli]") {
  const ProcessResult r = runOrator("--version");
  CHECK(r.exit_status == 0);
  CHECK_THAT(r.output, Catch::StartsWith("orator 0."));
}

TEST_CASE("cli: --help works on every subcommand and exits 0", "[cli]") {
  for (const char* args : {"--help", "render --help", "validate --help"}) {
    INFO(args);
    const ProcessResult r = runOrator(args);
    CHECK(r.exit_status == 0);
    CHECK_THAT(r.output, Catch::Contains("Usage"));
  }
}

TEST_CASE("cli: usage errors exit 2", "[cli]") {
  for (const char* args :
       {"", "frobnicate", "render", "render a.yaml --spp 0", "render a.yaml --spp many", "validate a.yaml --bogus"}) {
    INFO(args);
    CHECK(runOrator(args).exit_status == 2);
  }
}

TEST_CASE("cli: validate exits 0 on a good shot and 2 on a bad one, naming file and line", "[cli]") {
  ShotFixture fixture;
  CHECK(runOrator("validate " + quoted(fixture.write().string())).exit_status == 0);
  fixture.set(9, "  resolution: [64, big]");
  const std::string file = fixture.write().string();
  const ProcessResult r = runOrator("validate " + quoted(file));
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Catch::Contains(file + ":9:20:") && Catch::Contains("render.resolution[1]"));
}

TEST_CASE("cli: render exits 2 on bad input and writes nothing", "[cli]") {
  ShotFixture fixture;
  fixture.set(7, "    mesh: gone.obj");
  const ProcessResult r = runOrator("render " + quoted(fixture.write().string()));
  CHECK(r.exit_status == 2);
  CHECK_FALSE(std::filesystem::exists(fixture.folder / "out"));
}

TEST_CASE("cli: render exits 2 on bad overrides", "[cli]") {
  ShotFixture fixture;
  const std::string shot = quoted(fixture.write().string());
  for (const std::string& args : {std::string("--frames 3-1"), std::string("--resolution 64by32"),
                                  std::string("--out single.exr"), std::string("--out frames.####.tif")}) {
    INFO(args);
    CHECK(runOrator("render " + shot + " " + args).exit_status == 2);
  }
}

TEST_CASE("cli: render exits 0 and writes each frame's EXR and preview", "[cli]") {
  ShotFixture fixture;
  const ProcessResult r = runOrator("render " + quoted(fixture.write().string()) + " --frames 2-3");
  INFO(r.output);
  CHECK(r.exit_status == 0);
  CHECK_THAT(r.output, Catch::Contains("Progress: 100% (frame 2/2") && Catch::Contains("frame 2: 64x32") &&
                           Catch::Contains("frame 3: 64x32"));
  for (const char* name : {"ball.0002.exr", "ball.0002.png", "ball.0003.exr", "ball.0003.png"})
    CHECK(std::filesystem::is_regular_file(fixture.folder / "out" / name));
  CHECK_FALSE(std::filesystem::exists(fixture.folder / "out/ball.0001.exr"));
}

TEST_CASE("cli: --quiet prints nothing on success", "[cli]") {
  ShotFixture fixture;
  const ProcessResult r = runOrator("render --quiet --frames 1 " + quoted(fixture.write().string()));
  CHECK(r.exit_status == 0);
  CHECK(r.output.empty());
}

TEST_CASE("cli: an unknown command is named; an empty --out is an error", "[cli]") {
  const ProcessResult unknown = runOrator("frobnicate");
  CHECK(unknown.exit_status == 2);
  CHECK_THAT(unknown.output, Catch::Contains("unknown command 'frobnicate'") && Catch::Contains("render"));
  ShotFixture fixture;
  const ProcessResult empty = runOrator("render " + quoted(fixture.write().string()) + " --out ''");
  CHECK(empty.exit_status == 2);
  CHECK_THAT(empty.output, Catch::Contains("--out: an empty path"));
  CHECK_FALSE(std::filesystem::exists(fixture.folder / "out"));
}

TEST_CASE("cli: render exits 1 when the output cannot be written", "[cli]") {
  ShotFixture fixture;
  fixture.folder.write("out", "a file where the output folder should be");
  const ProcessResult r = runOrator("render " + quoted(fixture.write().string()));
  CHECK(r.exit_status == 1);
  CHECK_THAT(r.output, Catch::Contains("orator render:"));
}

TEST_CASE("cli: transcribe refuses a named pipe instead of waiting on it", "[cli]") {
  ShotFixture fixture;
  const std::filesystem::path pipe = fixture.folder / "phones.tsv";
  REQUIRE(::mkfifo(pipe.c_str(), 0600) == 0);
  const std::string wav = fixture.folder.write("take.wav", "RIFF").string();
  const ProcessResult r = runOrator("transcribe --phonemes " + quoted(pipe.string()) + " --audio " + quoted(wav));
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Catch::Contains("is a named pipe (FIFO), not a file"));
}

TEST_CASE("cli: validate checks a character's shot without making its textures", "[cli]") {
  // Making the synthetic textures takes about 15 s; a check must not wait for them.
  TempFolder folder;
  ::setenv("XDG_CACHE_HOME", (folder / "cache").c_str(), 1);
  const ProcessResult r = runOrator("validate " + quoted(std::string(ORATOR_SOURCE_DIR) + "/scenes/closeups/eye.yaml"));
  INFO(r.output);
  CHECK(r.exit_status == 0);
  CHECK_FALSE(std::filesystem::exists(folder / "cache/orator/textures"));
}
