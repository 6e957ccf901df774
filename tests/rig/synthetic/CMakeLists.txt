# The generators of synthetic data: the population, its scans and ground truth, the remeshed
# population, the articulatory model and the capture corpus.
orator_add_test_executable(rig_synthetic_tests
  SOURCES
    population_test.cpp
    face_design_test.cpp
    scan_synthesis_test.cpp
    scan_ground_truth_test.cpp
    remeshed_population_test.cpp
    procedural_skin_maps_test.cpp
    procedural_eye_maps_test.cpp
    procedural_teeth_map_test.cpp
  LIBRARIES orator_rig_synthetic OpenImageIO::OpenImageIO)
target_include_directories(rig_synthetic_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
orator_add_test_executable(rig_synthetic_corpus_tests
  SOURCES
    articulation_model_test.cpp
    articulation_trajectory_test.cpp
    capture_corpus_test.cpp
  LIBRARIES orator_rig_synthetic)
target_include_directories(rig_synthetic_corpus_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
