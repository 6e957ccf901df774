orator_add_test_executable(cli_tests
  SOURCES
    frame_spec_test.cpp
    output_pattern_test.cpp
    shot_reader_test.cpp
    shot_sections_test.cpp
    shot_performance_test.cpp
    character_geometry_test.cpp
    cli_exit_status_test.cpp
    render_interrupt_test.cpp
    render_progress_test.cpp
    face_head_obj_test.cpp face_file_test.cpp face_shot_test.cpp face_cli_test.cpp face_contact_sheet_test.cpp
    face_remesh_cli_test.cpp
    rig_cli_test.cpp character_visemes_test.cpp
  LIBRARIES orator_cli OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The CLI tests run the real executable.
add_dependencies(cli_tests orator)
