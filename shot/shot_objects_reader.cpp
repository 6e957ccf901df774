// The `objects:` section: OBJ meshes, each with a material and optionally subdivided.
#include "shot/shot_sections.h"
#include "io/file_kind.h"

namespace orator::shot {
namespace {

namespace fs = std::filesystem;

void readMaterial(ShotContext& context, const YAML::Node& node, const std::string& key, MaterialSpec& material) {
  YamlFields& fields = context.fields;
  if (!node.IsMap() || !node["type"]) {
    fields.report(node, "expected a material with a 'type' (diffuse, conductor, dielectric or subsurface)", key);
    return;
  }
  const auto type = fields.text(node["type"], joinKey(key, "type"));
  if (!type) return;
  auto roughness = [&] {
    if (node["roughness"])
      if (auto v = fields.number(node["roughness"], joinKey(key, "roughness"), 0, 1)) material.roughness = float(*v);
  };
  if (*type == "diffuse") {
    material.type = MaterialSpec::Type::Diffuse;
    if (!fields.checkMap(node, key, {"type", "color"}, {})) return;
    if (node["color"])
      if (auto v = fields.color(node["color"], joinKey(key, "color"), 1.0)) material.color = *v;
  } else if (*type == "conductor") {
    material.type = MaterialSpec::Type::Conductor;
    if (!fields.checkMap(node, key, {"type", "preset", "eta", "k", "roughness"}, {})) return;
    roughness();
    if (node["preset"] && (node["eta"] || node["k"]))
      fields.report(node["preset"], "give either a preset or eta and k, not both", joinKey(key, "preset"));
    if (node["preset"]) {
      if (auto v = fields.text(node["preset"], joinKey(key, "preset"))) {
        material.preset = *v;
        material.preset_location = fields.locate(node["preset"]);
        material.preset_key_path = joinKey(key, "preset");
      }
    } else if (node["eta"] && node["k"]) {
      if (auto v = fields.color(node["eta"], joinKey(key, "eta"))) material.eta = *v;
      if (auto v = fields.color(node["k"], joinKey(key, "k"))) material.k = *v;
    } else {
      fields.report(node, "a conductor needs a preset, or both eta and k", key);
    }
  } else if (*type == "dielectric") {
    material.type = MaterialSpec::Type::Dielectric;
    if (!fields.checkMap(node, key, {"type", "ior", "roughness", "tint"}, {})) return;
    roughness();
    if (node["ior"]) {
      if (auto v = fields.number(node["ior"], joinKey(key, "ior"), 0, 10, true)) {
        if (*v == 1.0)
          fields.report(node["ior"], "an index of 1 is no interface at all", joinKey(key, "ior"));
        else
          material.ior = float(*v);
      }
    }
    if (node["tint"])
      if (auto v = fields.color(node["tint"], joinKey(key, "tint"), 1.0)) material.tint = *v;
  } else if (*type == "subsurface") {
    material.type = MaterialSpec::Type::Subsurface;
    material.ior = 1.4f;
    material.roughness = 0.2f;
    if (!fields.checkMap(node, key, {"type", "color", "radius_mm", "ior", "roughness", "roughness_2", "lobe_mix", "specular"},
                         {}))
      return;
    roughness();
    if (node["color"])
      if (auto v = fields.color(node["color"], joinKey(key, "color"), 1.0)) material.color = *v;
    if (node["radius_mm"]) {
      if (auto v = fields.color(node["radius_mm"], joinKey(key, "radius_mm"))) {
        if (v->minCoeff() <= 0)
          fields.report(node["radius_mm"], "mean free paths must be positive", joinKey(key, "radius_mm"));
        else
          material.radius_mm = *v;
      }
    }
    if (node["ior"])
      if (auto v = fields.number(node["ior"], joinKey(key, "ior"), 1, 10, true)) material.ior = float(*v);
    if (node["roughness_2"])
      if (auto v = fields.number(node["roughness_2"], joinKey(key, "roughness_2"), 0, 1)) material.roughness_2 = float(*v);
    if (node["lobe_mix"])
      if (auto v = fields.number(node["lobe_mix"], joinKey(key, "lobe_mix"), 0, 1)) material.lobe_mix = float(*v);
    if (node["specular"])
      if (auto v = fields.number(node["specular"], joinKey(key, "specular"), 0, 1)) material.specular = float(*v);
  } else {
    fields.report(node["type"],
                  "unknown material type '" + *type + "' (expected diffuse, conductor, dielectric or subsurface)",
                  joinKey(key, "type"));
  }
}

}  // namespace

void readObjectsSection(ShotContext& context, const YAML::Node& node, Shot& shot) {
  YamlFields& fields = context.fields;
  if (!node.IsSequence()) {
    fields.report(node, "expected a list of objects", "objects");
    return;
  }
  for (size_t i = 0; i < node.size(); ++i) {
    const YAML::Node object = node[i];
    const std::string key = indexKey("objects", i);
    if (!fields.checkMap(object, key, {"name", "mesh", "color", "material", "subdivision"}, {"mesh"})) continue;
    ObjectSpec spec;
    spec.name = "object" + std::to_string(i);
    if (object["name"])
      if (auto v = fields.text(object["name"], joinKey(key, "name"))) spec.name = *v;
    if (object["color"] && object["material"])
      fields.report(object["color"], "give either a color (a diffuse material) or a material, not both",
                    joinKey(key, "color"));
    if (object["color"])
      if (auto v = fields.color(object["color"], joinKey(key, "color"), 1.0)) spec.material.color = *v;
    if (object["material"]) readMaterial(context, object["material"], joinKey(key, "material"), spec.material);
    if (object["subdivision"])
      if (auto v = fields.integer(object["subdivision"], joinKey(key, "subdivision"), 0, 6))
        spec.subdivision_level = int(*v);
    if (auto mesh = fields.text(object["mesh"], joinKey(key, "mesh"))) {
      spec.mesh = context.resolve(*mesh);
      spec.mesh_location = fields.locate(object["mesh"]);
      spec.mesh_key_path = joinKey(key, "mesh");
      if (const std::string why = whyNotAFile(spec.mesh); !why.empty())
        fields.report(object["mesh"], "mesh file " + spec.mesh.string() + ": " + why, joinKey(key, "mesh"));
    }
    shot.objects.push_back(spec);
  }
}

}  // namespace orator::shot
