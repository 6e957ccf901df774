orator_add_test_executable(rig_visemes_tests
  SOURCES
    sample_moments_test.cpp
    amari_index_test.cpp
    fast_ica_test.cpp
    deformation_pca_test.cpp
    viseme_space_test.cpp
  LIBRARIES orator_rig)
