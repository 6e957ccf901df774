# The renderer's input, plain values (description/scene_description.h) and the colour
# arithmetic that makes them (luminance, black bodies): what the pipeline builds and what the
# shot's camera, lights and render settings are written in, so the shot can speak it without
# linking the renderer.
add_library(orator_scene_description STATIC description/blackbody.cpp)
target_include_directories(orator_scene_description PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orator_scene_description PUBLIC Eigen3::Eigen)

# The renderer: geometry in, pixels out. It must not depend on rig/.
add_library(orator_renderer STATIC
  scene/camera_rays.cpp
  scene/embree_scene.cpp
  scene/subdivision_refiner.cpp
  scene/frame_scene.cpp
  scene/closed_mesh.cpp
  sampling/owen_sobol_batch.cpp
  sampling/piecewise_constant.cpp
  lights/environment_map.cpp
  lights/light_bounds.cpp
  lights/light_bvh.cpp
  lights/light_sampler.cpp
  integrator/path_tracer.cpp
  integrator/subsurface_walk.cpp
  integrator/frame_renderer.cpp
  film/pixel_filter.cpp
  film/exr_writer.cpp
  film/image_comparison.cpp
  color/display_preview.cpp
)
target_include_directories(orator_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orator_renderer
  PUBLIC orator_scene_description orator_io embree TBB::tbb orator_version
  PRIVATE OpenImageIO::OpenImageIO OpenSubdiv::osdCPU)
# The repo's OpenColorIO config, used for previews when $OCIO is not set.
set(ORATOR_DEFAULT_OCIO_CONFIG "${CMAKE_CURRENT_SOURCE_DIR}/color/orator.ocio" CACHE INTERNAL "")

# Materials: one file each, behind the interface in materials/material.h.
add_subdirectory(materials)
