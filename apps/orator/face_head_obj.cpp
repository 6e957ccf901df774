#include "face_head_obj.h"

#include <tiny_obj_loader.h>
#include <unistd.h>

#include "face/part_placement.h"
#include "template/obj_export.h"

namespace orator::app {
namespace {

size_t partVertexCount(const rig::HeadParts& p) {
  size_t n = 0;
  for (const rig::PartMesh* part : {&p.leftEyeball, &p.rightEyeball, &p.leftCornea, &p.rightCornea, &p.upperGum,
                                    &p.lowerGum, &p.upperTeeth, &p.lowerTeeth, &p.tongue})
    n += part->positions.size();
  return n;
}

// The export writes a folder of OBJs; this one is hidden beside the target and removed again.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::filesystem::path& beside)
      : path_(beside.parent_path() / ("." + beside.filename().string() + ".parts" + std::to_string(::getpid()))) {}
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace

rig::HeadTemplate headWithSkin(const rig::HeadTemplate& head, const rig::Shape& skin) {
  rig::HeadTemplate designed = head;
  designed.skin.positions = skin;
  designed.parts = rig::placePartsOnSkin(head, skin);
  return designed;
}

void writeHeadObj(const std::filesystem::path& path, const rig::HeadTemplate& head) {
  const std::filesystem::path target = path.parent_path().empty() ? std::filesystem::path(".") / path : path;
  const ScratchFolder scratch(target);
  try {
    rig::writeHeadTemplateObjs(head, scratch.path());
    std::filesystem::rename(scratch.path() / "head_template.obj", target);  // same folder: atomic
  } catch (const std::filesystem::filesystem_error& e) {
    throw std::runtime_error(path.string() + ": cannot write: " + e.code().message());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path.string() + ": cannot write: " + e.what());
  }
}

rig::Shape readSkinFromObj(const std::filesystem::path& path, const rig::HeadTemplate& head) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!std::filesystem::is_regular_file(path)) throw HeadObjError(path.string() + ": file not found");
  if (!reader.ParseFromFile(path.string(), config)) {
    std::string why = reader.Error();
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    throw HeadObjError(path.string() + ": cannot read OBJ: " + (why.empty() ? std::string("unknown error") : why));
  }
  const std::vector<tinyobj::real_t>& v = reader.GetAttrib().vertices;
  const size_t count = v.size() / 3, skin = head.skin.positions.size(), whole = skin + partVertexCount(head.parts);
  if (count != skin && count != whole)
    throw HeadObjError(path.string() + ": " + std::to_string(count) +
                       " vertices; a face in the template's topology has " + std::to_string(skin) +
                       " (the skin alone) or " + std::to_string(whole) +
                       " (skin and parts, as `orator face design` writes it)");
  rig::Shape shape(skin);
  for (size_t i = 0; i < skin; ++i) {
    shape[i] = Eigen::Vector3f(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    if (!shape[i].allFinite())
      throw HeadObjError(path.string() + ": vertex " + std::to_string(i + 1) + " is not a finite number");
  }
  return shape;
}

}  // namespace orator::app
