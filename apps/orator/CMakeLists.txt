# The `orator` command. Everything but main() is in a library so the tests can reach it.
add_library(orator_cli STATIC
  frame_spec.cpp
  output_pattern.cpp
  shot_error.cpp
  yaml_fields.cpp
  shot_reader.cpp
  shot_lights_reader.cpp
  shot_objects_reader.cpp
  render_progress.cpp
  obj_mesh_loader.cpp
  scene_assembly.cpp
  shot_outputs.cpp
  shot_performance_reader.cpp
  shot_character_reader.cpp
  character_geometry.cpp
  shot_performance.cpp
  render_command.cpp
  validate_command.cpp
  transcribe_command.cpp
  face_file.cpp face_head_obj.cpp face_projection_report.cpp face_contact_sheet.cpp
  face_command.cpp face_design_command.cpp face_project_command.cpp face_contact_sheet_command.cpp
  face_scans_command.cpp face_remesh_command.cpp
  tile_sheet.cpp rig_model_cache.cpp character_visemes.cpp rig_model_report.cpp rig_snapshots.cpp
  rig_command.cpp rig_build_command.cpp rig_corpus_command.cpp rig_info_command.cpp rig_snapshots_command.cpp
)
target_include_directories(orator_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orator_cli PUBLIC orator_renderer orator_rig yaml-cpp CLI11::CLI11 tinyobjloader::tinyobjloader orator_version)
target_compile_definitions(orator_cli PRIVATE ORATOR_DEFAULT_OCIO_CONFIG="${ORATOR_DEFAULT_OCIO_CONFIG}")
# Face Space tools (face_*.cpp): JSON and labels, and the contact sheet's default look.
target_link_libraries(orator_cli PRIVATE nlohmann_json::nlohmann_json fmt::fmt OpenImageIO::OpenImageIO orator_atomic_output)
target_compile_definitions(orator_cli PRIVATE ORATOR_DEFAULT_LOOK_SHOT="${PROJECT_SOURCE_DIR}/scenes/hello.yaml")

add_executable(orator main.cpp)
target_link_libraries(orator PRIVATE orator_cli)
# The binary sits at the top of build/, where the README's commands expect it.
set_target_properties(orator PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
