#pragma once
// A designed head as one Wavefront OBJ (skin and parts, through the template's OBJ export), and
// the skin read back from an OBJ in the template's topology, for `orator face project`.
#include <filesystem>
#include <stdexcept>

#include "face/face_space.h"
#include "template/head_template.h"

namespace orator::app {

struct HeadObjError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The template with `skin` as its skin positions and the parts placed on it (§IV-B).
rig::HeadTemplate headWithSkin(const rig::HeadTemplate& head, const rig::Shape& skin);

// Writes `path` atomically: the skin (`o skin`, a group per region) and every part, as
// rig::writeHeadTemplateObjs's head_template.obj. Throws std::runtime_error naming the file.
void writeHeadObj(const std::filesystem::path& path, const rig::HeadTemplate& head);

// The skin positions of an OBJ whose vertices are the template's skin's, in order: either the
// skin alone or a whole head as writeHeadObj writes it (the skin's vertices come first).
// Throws HeadObjError naming the file and what is wrong.
rig::Shape readSkinFromObj(const std::filesystem::path& path, const rig::HeadTemplate& head);

}  // namespace orator::app
