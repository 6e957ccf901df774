# The face rig: math on meshes (Eigen) and the speech front end; no rendering code, and no
# dependency on renderer/.
add_library(orator_rig STATIC
  speech/unicode_text.cpp
  speech/text_file.cpp
  speech/transcription_error.cpp
  speech/timed_phoneme.cpp
  speech/ipa_features.cpp
  speech/viseme.cpp
  speech/viseme_classification.cpp
  speech/viseme_mapping.cpp
  speech/phoneme_notation.cpp
  speech/espeak_engine.cpp
  speech/espeak_ipa_names.cpp
  speech/espeak_phoneme_tables.cpp
  speech/espeak_mnemonics.cpp
  speech/espeak_synthesis.cpp
  speech/phoneme_tsv_reader.cpp
  speech/textgrid_reader.cpp
  speech/wav_writer.cpp
  speech/viseme_timeline_io.cpp
  speech/transcription.cpp
)
target_include_directories(orator_rig PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orator_rig
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::ESPEAKNG nlohmann_json::nlohmann_json fmt::fmt orator_atomic_output
          OpenImageIO::OpenImageIO tinyobjloader::tinyobjloader yaml-cpp)
add_subdirectory(template)
add_subdirectory(face)
add_subdirectory(scan)
add_subdirectory(remesh)
add_subdirectory(visemes)
