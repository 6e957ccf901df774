# Material tests: χ² tests of each material's sampling against its pdf (pbrt-v4 style), sampling
# consistency, energy conservation and reciprocity, and the χ² machinery's own tests.
orator_add_test_executable(material_tests
  SOURCES
    chi2_test_support.cpp
    chi2_test_support_test.cpp
    material_test_support.cpp
    microfacet_ggx_test.cpp
    shading_frame_test.cpp
    fresnel_test.cpp
    diffuse_material_test.cpp
    rough_conductor_test.cpp
    rough_dielectric_test.cpp
    chandrasekhar_h_test.cpp
    subsurface_material_test.cpp
    image_texture_test.cpp
  LIBRARIES orator_renderer OpenImageIO::OpenImageIO)
target_include_directories(material_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
