#include "scan/scan_loading.h"

#include "scan/ply_reader.h"
#include "scan/scan_exr_io.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace orator::rig {
namespace {

float srgbToLinear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

}  // namespace

ScannedTriangles readObjMesh(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw ScanFileError(path.string() + ": no such scan file");
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = true;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path.string(), config)) {
    std::string why = reader.Error();
    while (!why.empty() && std::isspace(static_cast<unsigned char>(why.back()))) why.pop_back();
    throw ScanFileError(path.string() + ": cannot read OBJ: " + (why.empty() ? "unknown error" : why));
  }
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  ScannedTriangles mesh;
  const std::size_t count = attrib.vertices.size() / 3;
  const bool colored = attrib.colors.size() == attrib.vertices.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3f p(attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]);
    if (!p.allFinite()) throw ScanFileError(path.string() + ": vertex " + std::to_string(i + 1) + " is not finite");
    mesh.positions.push_back(p);
  }
  const auto colorOf = [&](int v) {
    if (!colored) return Eigen::Vector3f(0.5f, 0.5f, 0.5f);
    const float* c = &attrib.colors[3 * std::size_t(v)];
    return Eigen::Vector3f(srgbToLinear(c[0]), srgbToLinear(c[1]), srgbToLinear(c[2]));
  };
  for (const tinyobj::shape_t& shape : reader.GetShapes())
    for (std::size_t k = 0; k + 2 < shape.mesh.indices.size(); k += 3) {
      std::array<int, 3> triangle;
      for (int c = 0; c < 3; ++c) {
        triangle[c] = shape.mesh.indices[k + std::size_t(c)].vertex_index;
        if (triangle[c] < 0 || std::size_t(triangle[c]) >= count)
          throw ScanFileError(path.string() + ": shape '" + shape.name + "' refers to vertex " +
                              std::to_string(triangle[c] + 1) + ", but the file has " + std::to_string(count));
      }
      mesh.triangles.push_back(triangle);
      mesh.cornerColors.push_back({colorOf(triangle[0]), colorOf(triangle[1]), colorOf(triangle[2])});
    }
  if (mesh.triangles.empty()) throw ScanFileError(path.string() + ": the OBJ has no faces");
  return mesh;
}

CylindricalScan loadScan(const std::filesystem::path& path, const ScannerSettings& meshSampling) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (extension == ".exr") return readCylindricalScan(path);
  if (extension == ".obj") return scanTriangles(readObjMesh(path), meshSampling);
  if (extension == ".ply") return scanTriangles(readPlyMesh(path), meshSampling);
  throw ScanFileError(path.string() + ": unknown scan format '" + extension +
                      "' (expected .exr, .obj or .ply; docs/scan-format.md)");
}

}  // namespace orator::rig
