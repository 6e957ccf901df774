#include "scan/ply_reader.h"

#include "scan/scan_exr_io.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace orator::rig {
namespace {

enum class PlyFormat { ascii, binaryLittleEndian, binaryBigEndian };

struct PlyProperty {
  std::string name;
  std::string type;       // the value type, or the list's item type
  std::string countType;  // empty unless a list
};

struct PlyElement {
  std::string name;
  long count = 0;
  std::vector<PlyProperty> properties;
};

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw ScanFileError(path.string() + ": " + what);
}

int typeSize(const std::string& type) {
  static const std::map<std::string, int> sizes = {
      {"char", 1},   {"uchar", 1},   {"int8", 1},   {"uint8", 1},    {"short", 2},  {"ushort", 2},
      {"int16", 2},  {"uint16", 2},  {"int", 4},    {"uint", 4},     {"int32", 4},  {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

bool isFloatType(const std::string& type) {
  return type == "float" || type == "float32" || type == "double" || type == "float64";
}

// Reads one value of a property in any of the three encodings.
class PlyValueReader {
 public:
  PlyValueReader(std::istream& in, PlyFormat format, const std::filesystem::path& path)
      : in_(in), format_(format), path_(path) {}

  double read(const std::string& type, const std::string& where) {
    if (format_ == PlyFormat::ascii) {
      double value;
      if (!(in_ >> value)) fail(path_, where + ": expected a number");
      return value;
    }
    const int size = typeSize(type);
    unsigned char bytes[8];
    if (!in_.read(reinterpret_cast<char*>(bytes), size)) fail(path_, where + ": the file ends early");
    // The host is little-endian (x86-64, the only farm target).
    if (format_ == PlyFormat::binaryBigEndian) std::reverse(bytes, bytes + size);
    return decode(type, bytes);
  }

 private:
  static double decode(const std::string& type, const unsigned char* b) {
    const auto as = [b](auto value) {
      std::memcpy(&value, b, sizeof value);
      return double(value);
    };
    if (type == "char" || type == "int8") return as(std::int8_t{});
    if (type == "uchar" || type == "uint8") return as(std::uint8_t{});
    if (type == "short" || type == "int16") return as(std::int16_t{});
    if (type == "ushort" || type == "uint16") return as(std::uint16_t{});
    if (type == "int" || type == "int32") return as(std::int32_t{});
    if (type == "uint" || type == "uint32") return as(std::uint32_t{});
    if (type == "float" || type == "float32") return as(float{});
    return as(double{});
  }

  std::istream& in_;
  PlyFormat format_;
  const std::filesystem::path& path_;
};

}  // namespace

ScannedTriangles readPlyMesh(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the file");
  std::string line;
  int lineNumber = 1;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) fail(path, "line 1: not a PLY file (no 'ply' magic)");
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  bool sawFormat = false;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    const std::string where = "line " + std::to_string(lineNumber);
    if (keyword == "end_header") break;
    if (keyword == "comment" || keyword == "obj_info" || keyword.empty()) continue;
    if (keyword == "format") {
      std::string name;
      words >> name;
      if (name == "ascii") format = PlyFormat::ascii;
      else if (name == "binary_little_endian") format = PlyFormat::binaryLittleEndian;
      else if (name == "binary_big_endian") format = PlyFormat::binaryBigEndian;
      else fail(path, where + ": unknown format '" + name + "'");
      sawFormat = true;
    } else if (keyword == "element") {
      PlyElement element;
      if (!(words >> element.name >> element.count) || element.count < 0)
        fail(path, where + ": expected 'element NAME COUNT'");
      elements.push_back(element);
    } else if (keyword == "property") {
      if (elements.empty()) fail(path, where + ": a property before any element");
      PlyProperty property;
      words >> property.type;
      if (property.type == "list") words >> property.countType >> property.type;
      words >> property.name;
      if (property.name.empty() || typeSize(property.type) == 0 ||
          (!property.countType.empty() && typeSize(property.countType) == 0))
        fail(path, where + ": cannot read property '" + line + "'");
      elements.back().properties.push_back(property);
    } else {
      fail(path, where + ": unknown header keyword '" + keyword + "'");
    }
  }
  if (!sawFormat) fail(path, "the header has no format line");

  ScannedTriangles mesh;
  std::vector<Eigen::Vector3f> vertexColors;
  PlyValueReader reader(in, format, path);
  for (const PlyElement& element : elements) {
    const bool vertices = element.name == "vertex", faces = element.name == "face";
    for (long i = 0; i < element.count; ++i) {
      const std::string where = element.name + " " + std::to_string(i);
      std::map<std::string, double> values;
      std::vector<int> corners;
      for (const PlyProperty& property : element.properties) {
        if (property.countType.empty()) {
          values[property.name] = reader.read(property.type, where + " " + property.name);
          continue;
        }
        const double count = reader.read(property.countType, where + " " + property.name);
        if (count < 0 || count > 1000) fail(path, where + ": implausible list length " + std::to_string(count));
        for (int k = 0; k < int(count); ++k)
          corners.push_back(int(reader.read(property.type, where + " " + property.name)));
        if (property.name != "vertex_indices" && property.name != "vertex_index") corners.clear();
      }
      if (vertices) {
        if (!values.count("x") || !values.count("y") || !values.count("z"))
          fail(path, "the vertex element has no x, y and z properties");
        const Eigen::Vector3f p{float(values["x"]), float(values["y"]), float(values["z"])};
        if (!p.allFinite()) fail(path, where + ": non-finite position");
        mesh.positions.push_back(p);
        Eigen::Vector3f color = Eigen::Vector3f::Constant(0.5f);
        if (values.count("red") && values.count("green") && values.count("blue")) {
          const auto& type = std::find_if(element.properties.begin(), element.properties.end(),
                                          [](const PlyProperty& q) { return q.name == "red"; })->type;
          const float scale = isFloatType(type) ? 1.f : 1.f / 255;
          const auto linear = [](float srgb) {
            return srgb <= 0.04045f ? srgb / 12.92f : std::pow((srgb + 0.055f) / 1.055f, 2.4f);
          };
          color = {linear(float(values["red"]) * scale), linear(float(values["green"]) * scale),
                   linear(float(values["blue"]) * scale)};
        }
        vertexColors.push_back(color);
      } else if (faces) {
        if (corners.size() < 3) fail(path, where + ": a face needs at least 3 vertices");
        for (int c : corners)
          if (c < 0 || std::size_t(c) >= mesh.positions.size())
            fail(path, where + ": vertex index " + std::to_string(c) + " out of range");
        for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
          mesh.triangles.push_back({corners[0], corners[k], corners[k + 1]});
          mesh.cornerColors.push_back({vertexColors[std::size_t(corners[0])], vertexColors[std::size_t(corners[k])],
                                       vertexColors[std::size_t(corners[k + 1])]});
        }
      }
    }
  }
  if (mesh.triangles.empty()) fail(path, "the mesh has no faces");
  return mesh;
}

}  // namespace orator::rig
