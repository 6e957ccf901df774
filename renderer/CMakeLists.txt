# The renderer: geometry in, pixels out. It must not depend on rig/.
add_library(orator_renderer STATIC
  scene/camera_rays.cpp
  scene/embree_scene.cpp
  scene/subdivision_refiner.cpp
  scene/frame_scene.cpp
  sampling/owen_sobol_batch.cpp
  sampling/piecewise_constant.cpp
  lights/blackbody.cpp
  lights/environment_map.cpp
  lights/light_sampler.cpp
  integrator/path_tracer.cpp
  integrator/frame_renderer.cpp
  film/pixel_filter.cpp
  film/exr_writer.cpp
  color/display_preview.cpp
)
target_include_directories(orator_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orator_renderer
  PUBLIC Eigen3::Eigen embree TBB::tbb orator_version
  PRIVATE OpenImageIO::OpenImageIO OpenSubdiv::osdCPU orator_atomic_output)
# The repo's OpenColorIO config, used for previews when $OCIO is not set.
set(ORATOR_DEFAULT_OCIO_CONFIG "${CMAKE_CURRENT_SOURCE_DIR}/color/orator.ocio" CACHE INTERNAL "")

# Materials: one file each, behind the interface in materials/material.h.
add_subdirectory(materials)
