# The one library that joins the rig and the renderer (docs/architecture.md): it resolves a
# shot's character (its face designed, read or remeshed), poses it, assembles the renderer's
# scene, transcribes the performance, finds the rig model, and renders the sheets that show the
# rig (the population contact sheet, Fig. 10's snapshots), and makes the dailies.
add_library(orator_pipeline STATIC
  character.cpp
  character_textures.cpp
  character_geometry.cpp
  character_materials.cpp
  character_pose.cpp
  character_visemes.cpp
  character_animation.cpp
  obj_mesh_loader.cpp
  scene_assembly.cpp
  performance.cpp
  rig_model_cache.cpp
  shot_outputs.cpp
  dailies.cpp
  rendered_frames.cpp
  farm_job.cpp
  shot_renderer.cpp
  tile_sheet.cpp
  contact_sheet.cpp
  viseme_snapshots.cpp
)
target_include_directories(orator_pipeline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(orator_pipeline
  PUBLIC orator_shot orator_renderer orator_rig_synthetic orator_rig_animation orator_rig_visemes orator_rig_remesh orator_rig_face
         orator_rig_speech orator_rig_scan orator_rig_template orator_io
  PRIVATE OpenImageIO::OpenImageIO fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(orator_pipeline PRIVATE ORATOR_DEFAULT_OCIO_CONFIG="${ORATOR_DEFAULT_OCIO_CONFIG}")
