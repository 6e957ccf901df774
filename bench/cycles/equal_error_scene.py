# The scenes of bench/equal_error_benchmark.cpp, built and rendered in Blender Cycles (issue 15).
# The benchmark writes each scene as a JSON file and one OBJ per mesh; this script builds the
# same scene in Cycles and renders it at every sample count asked for, timing each render.
#
#   blender -b --factory-startup --python bench/cycles/equal_error_scene.py -- \
#       --scene scene.json --out DIR --samples 4,16,64,1024 [--threads 2]
#
# writes DIR/cycles_<spp>.exr (32-bit float) and DIR/cycles_times.json ({"<spp>": seconds}).
# The time is that of bpy.ops.render.render() alone: Cycles' scene sync, BVH build and path
# tracing, not Blender's start-up or the file writes.
#
# The JSON is in Orator's frame (centimetres, Y up); Blender's is Z up, so (x, y, z) maps to
# (x, -z, y), 1 cm to 1 unit. Materials are Lambertian (Diffuse BSDF), or a Subsurface
# Scattering node (Random Walk; $ORATOR_CYCLES_SSS picks another falloff) where the mesh has a
# subsurface radius, lights are one- or
# two-sided rectangles given by their radiance, the world a uniform radiance. Every bounce
# limit is the scene's; no clamping, no denoising, no adaptive sampling, a one-pixel box filter,
# so Cycles renders the unbiased estimate of each pixel that Orator renders.
import argparse
import json
import os
import sys
import time

import bpy
from mathutils import Matrix, Vector


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser()
    parser.add_argument("--scene", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--samples", required=True, help="comma-separated sample counts")
    parser.add_argument("--threads", type=int, default=2)
    return parser.parse_args(argv)


def blender(v):
    return Vector((v[0], -v[2], v[1]))


def settings(scene, spec, threads):
    scene.render.engine = "CYCLES"
    cycles = scene.cycles
    cycles.device = "CPU"
    cycles.use_adaptive_sampling = False
    cycles.use_denoising = False
    for limit in ("max_bounces", "diffuse_bounces", "glossy_bounces", "transmission_bounces",
                  "transparent_max_bounces", "volume_bounces"):
        setattr(cycles, limit, spec["max_bounces"])
    cycles.sample_clamp_direct = 0
    cycles.sample_clamp_indirect = 0
    cycles.blur_glossy = 0
    cycles.pixel_filter_type = "BOX"
    cycles.filter_width = 1.0
    scene.render.threads_mode = "FIXED"
    scene.render.threads = threads
    scene.render.resolution_x, scene.render.resolution_y = spec["resolution"]
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.render.use_compositing = False
    scene.render.use_sequencer = False
    scene.view_settings.view_transform = "Standard"
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"


def add_camera(scene, c):
    data = bpy.data.cameras.new("camera")
    data.lens = c["focal_length_mm"]
    data.sensor_width = c["sensor_width_mm"]
    data.sensor_fit = "HORIZONTAL"
    data.clip_start = 0.1
    data.clip_end = 1e6
    camera = bpy.data.objects.new("camera", data)
    position = blender(c["position"])
    forward = (blender(c["look_at"]) - position).normalized()
    right = forward.cross(blender(c["up"])).normalized()
    up = right.cross(forward)
    rotation = Matrix((right, up, -forward)).transposed()  # columns: the camera's x, y, z
    camera.matrix_world = Matrix.Translation(position) @ rotation.to_4x4()
    scene.collection.objects.link(camera)
    scene.camera = camera


def black_material():
    if "black" not in bpy.data.materials:
        material = bpy.data.materials.new("black")
        material.use_nodes = True
        nodes = material.node_tree.nodes
        nodes.clear()
        bsdf = nodes.new("ShaderNodeBsdfDiffuse")
        bsdf.inputs["Color"].default_value = (0, 0, 0, 1)
        output = nodes.new("ShaderNodeOutputMaterial")
        material.node_tree.links.new(bsdf.outputs["BSDF"], output.inputs["Surface"])
    return bpy.data.materials["black"]


def add_rect_light(scene, i, r):
    if r["two_sided"]:
        raise ValueError("rect light %d: Cycles' area lights are one-sided" % i)
    half_u, half_v = blender(r["half_u"]), blender(r["half_v"])
    data = bpy.data.lights.new("rect%d" % i, type="AREA")
    data.shape = "RECTANGLE"
    data.size = 2 * half_u.length
    data.size_y = 2 * half_v.length
    radiance = r["radiance"]
    peak = max(radiance)
    # Cycles 3.4's area light of power P has radiance P / (4 A), A in square units (measured: a
    # light seen by the camera; bench/README.md).
    data.energy = peak * 4 * data.size * data.size_y
    data.color = [c / peak for c in radiance]
    data.use_shadow = True
    data.cycles.cast_shadow = True
    light = bpy.data.objects.new("rect%d" % i, data)
    # Orator's area lights are seen by the camera and in reflections; a new light object is not.
    for ray in ("camera", "diffuse", "glossy", "transmission", "volume_scatter"):
        setattr(light, "visible_" + ray, True)
    # Cycles' area lights emit along their -Z: x along half_u, y along -half_v puts z = -(u × v).
    x, y = half_u.normalized(), -half_v.normalized()
    rotation = Matrix((x, y, x.cross(y))).transposed()
    light.matrix_world = Matrix.Translation(blender(r["center"])) @ rotation.to_4x4()
    scene.collection.objects.link(light)
    # Orator's rect light is a surface: black from behind, and it hides what lies behind it.
    # Cycles' light is neither, so a black card sits just behind it.
    front = half_u.cross(half_v).normalized()
    behind = blender(r["center"]) - 1e-3 * max(half_u.length, half_v.length) * front
    corners = [behind + su * half_u + sv * half_v for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    mesh = bpy.data.meshes.new("card%d" % i)
    mesh.from_pydata(corners, [], [(0, 1, 2, 3)])
    card = bpy.data.objects.new("card%d" % i, mesh)
    card.data.materials.append(black_material())
    scene.collection.objects.link(card)


def add_mesh(scene, folder, i, m):
    before = set(bpy.data.objects)
    bpy.ops.wm.obj_import(filepath=os.path.join(folder, m["obj"]), forward_axis="NEGATIVE_Z", up_axis="Y")
    material = bpy.data.materials.new("diffuse%d" % i)
    material.use_nodes = True
    nodes = material.node_tree.nodes
    nodes.clear()
    if "subsurface_radius" in m:
        # Orator's subsurface body without its coat: random walk, radius the mean free path.
        bsdf = nodes.new("ShaderNodeSubsurfaceScattering")
        bsdf.falloff = os.environ.get("ORATOR_CYCLES_SSS", "RANDOM_WALK")
        bsdf.inputs["Color"].default_value = list(m["albedo"]) + [1]
        bsdf.inputs["Scale"].default_value = 1.0
        bsdf.inputs["Radius"].default_value = list(m["subsurface_radius"])
        if "Anisotropy" in bsdf.inputs:
            bsdf.inputs["Anisotropy"].default_value = 0.0
        output_name = "BSSRDF"
    else:
        bsdf = nodes.new("ShaderNodeBsdfDiffuse")
        bsdf.inputs["Color"].default_value = list(m["albedo"]) + [1]
        bsdf.inputs["Roughness"].default_value = 0
        output_name = "BSDF"
    output = nodes.new("ShaderNodeOutputMaterial")
    material.node_tree.links.new(bsdf.outputs[output_name], output.inputs["Surface"])
    for obj in set(bpy.data.objects) - before:
        obj.data.materials.clear()
        obj.data.materials.append(material)
        # Orator shades the interpolated normals with no terminator offset.
        obj.cycles.shadow_terminator_geometry_offset = 0.0
        obj.cycles.shadow_terminator_offset = 0.0


def build(spec, folder, threads):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    settings(scene, spec, threads)
    world = bpy.data.worlds.new("sky")
    world.use_nodes = True
    background = world.node_tree.nodes["Background"]
    background.inputs["Color"].default_value = list(spec["environment"]) + [1]
    background.inputs["Strength"].default_value = 1
    scene.world = world
    add_camera(scene, spec["camera"])
    for i, r in enumerate(spec["rect_lights"]):
        add_rect_light(scene, i, r)
    for i, m in enumerate(spec["meshes"]):
        add_mesh(scene, folder, i, m)
    return scene


def main():
    args = arguments()
    with open(args.scene) as f:
        spec = json.load(f)
    scene = build(spec, os.path.dirname(os.path.abspath(args.scene)), args.threads)
    times = {}
    for index, samples in enumerate(int(s) for s in args.samples.split(",")):
        scene.cycles.samples = samples
        scene.cycles.seed = 1 + index
        start = time.perf_counter()
        bpy.ops.render.render()
        times[str(samples)] = time.perf_counter() - start
        bpy.data.images["Render Result"].save_render(os.path.join(args.out, "cycles_%d.exr" % samples))
        print("cycles: %d spp in %.2f s" % (samples, times[str(samples)]), flush=True)
    with open(os.path.join(args.out, "cycles_times.json"), "w") as f:
        json.dump(times, f)


main()
