orator_add_test_executable(rig_face_tests
  SOURCES
    population_test.cpp
    face_space_test.cpp
    attribute_sliders_test.cpp
    reference_projection_test.cpp
    face_design_test.cpp
    texture_space_test.cpp
    face_model_test.cpp
    jaw_rig_test.cpp
    procrustes_test.cpp
  LIBRARIES orator_rig)
