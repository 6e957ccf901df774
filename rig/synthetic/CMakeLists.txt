# Every generator of SYNTHETIC data, which stands in for the scans and the speech capture the
# repo does not ship: the population and its faces, their scans and ground truth, the remeshed
# population, the articulatory model and the capture corpus, and the default Face Space and
# rig model learned from them. The stages never link this; tests, the pipeline, the CLI and
# the benchmarks do. The procedural skin and eye textures are here too.
orator_rig_stage(synthetic
  SOURCES
    face_shaping.cpp
    population.cpp
    synthetic_face_model.cpp
    face_design.cpp
    synthetic_skin_texture.cpp
    scan_synthesis.cpp
    scan_ground_truth.cpp
    remeshed_population.cpp
    articulation_targets.cpp
    articulation_trajectory.cpp
    articulation_model.cpp
    capture_sentences.cpp
    capture_corpus.cpp
    synthetic_rig_model.cpp
    facs_expressions.cpp
    held_out_truth.cpp
    solid_noise.cpp
    skin_texel_atlas.cpp
    procedural_skin_maps.cpp
    procedural_eye_maps.cpp
    procedural_teeth_map.cpp
  PUBLIC orator_rig_animation orator_rig_visemes orator_rig_remesh orator_rig_face orator_rig_scan orator_rig_speech orator_rig_template
         orator_rig_math orator_io
  PRIVATE yaml-cpp fmt::fmt TBB::tbb
)
