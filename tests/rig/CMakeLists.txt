orator_add_test_executable(rig_speech_tests
  SOURCES
    speech/ipa_features_test.cpp
    speech/viseme_classification_test.cpp
    speech/viseme_mapping_test.cpp
    speech/phoneme_notation_test.cpp
    speech/phoneme_tsv_reader_test.cpp
    speech/textgrid_reader_test.cpp
    speech/viseme_timeline_io_test.cpp
    speech/wav_writer_test.cpp
    speech/espeak_ipa_names_test.cpp
    speech/espeak_synthesis_test.cpp
    speech/espeak_inventory_test.cpp
    speech/transcription_test.cpp
  LIBRARIES orator_rig)
add_subdirectory(template)
add_subdirectory(face)
add_subdirectory(scan)
