// The head OBJ that `orator face design` writes, and the skin read back from one.
#include "face_head_obj.h"

#include <catch2/catch.hpp>

#include "face/face_design.h"
#include "support/temp_folder.h"

using namespace orator::app;

TEST_CASE("face head OBJ: a designed head's OBJ reads back as its skin, another topology is refused", "[face]") {
  const orator::test::TempFolder folder;
  const orator::rig::HeadTemplate head = orator::rig::makeHeadTemplate();
  const orator::rig::Shape skin = orator::rig::designFace({0.2f, 30.0f, 0.4f});
  writeHeadObj(folder / "head.obj", headWithSkin(head, skin));
  const orator::rig::Shape read = readSkinFromObj(folder / "head.obj", head);
  REQUIRE(read.size() == skin.size());
  float worst = 0;
  for (size_t i = 0; i < skin.size(); ++i) worst = std::max(worst, (read[i] - skin[i]).norm());
  CHECK(worst < 1e-4f);  // OBJ's six significant digits
  // The export's scratch folder is gone: the OBJ is all that is left.
  CHECK(std::distance(std::filesystem::directory_iterator(folder.path()), std::filesystem::directory_iterator()) == 1);

  folder.write("triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  CHECK_THROWS_WITH(readSkinFromObj(folder / "triangle.obj", head),
                    Catch::Contains("3 vertices") && Catch::Contains(std::to_string(head.skin.positions.size())));
}
