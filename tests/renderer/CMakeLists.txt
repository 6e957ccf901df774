orator_add_test_executable(renderer_tests
  SOURCES
    film/exr_writer_test.cpp
    film/image_comparison_test.cpp
    film/pixel_filter_test.cpp
    color/display_preview_test.cpp
    sampling/owen_sobol_sampler_test.cpp
    sampling/owen_sobol_batch_test.cpp
    sampling/piecewise_constant_test.cpp
    sampling/sin_cos_test.cpp
    lights/environment_map_test.cpp
    lights/light_sampler_test.cpp
    description/blackbody_test.cpp
    scene/subdivision_refiner_test.cpp
    scene/frame_scene_test.cpp
    scene/camera_rays_test.cpp
    scene/embree_scene_test.cpp
    scene/closed_mesh_test.cpp
    integrator/path_tracer_test.cpp
    integrator/white_furnace_test.cpp
    integrator/glass_slab_test.cpp
    integrator/subsurface_walk_test.cpp
    integrator/normal_map_test.cpp
  LIBRARIES orator_renderer OpenImageIO::OpenImageIO)
target_include_directories(renderer_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(materials)

# Glass against Blender Cycles (issue 21): runs Blender headless, so it is its own executable,
# which exits 77 (skipped) where there is no Blender. Label `cycles`: `ctest -LE cycles` leaves it
# out, `ctest -L cycles` runs only it (about half a minute on 2 cores).
add_executable(cycles_comparison_tests integrator/cycles_glass_test.cpp)
target_link_libraries(cycles_comparison_tests PRIVATE Catch2::Catch2 orator_renderer OpenImageIO::OpenImageIO)
target_include_directories(cycles_comparison_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(cycles_comparison_tests PRIVATE
  ORATOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ORATOR_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_test(NAME "cycles_comparison_tests: glass sphere against Blender Cycles" COMMAND cycles_comparison_tests)
set_tests_properties("cycles_comparison_tests: glass sphere against Blender Cycles" PROPERTIES
  SKIP_RETURN_CODE 77 LABELS cycles TIMEOUT 900)
