orator_add_test_executable(pipeline_tests
  SOURCES
    character_test.cpp
    character_textures_test.cpp
    character_geometry_test.cpp
    character_pose_test.cpp
    character_visemes_test.cpp
    character_animation_test.cpp
    performance_test.cpp
    dailies_test.cpp
    rendered_frames_test.cpp
    farm_job_test.cpp
  LIBRARIES orator_pipeline OpenImageIO::OpenImageIO)
target_include_directories(pipeline_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
