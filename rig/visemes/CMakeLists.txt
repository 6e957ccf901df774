# Viseme Space (§V): the ICA chain of §V-B (centring, PCA, sphering, FastICA). docs/viseme-space.md.
target_sources(orator_rig PRIVATE
  sample_moments.cpp
  amari_index.cpp
  fast_ica.cpp
  deformation_pca.cpp
  viseme_space.cpp
)
# The synthetic speech capture corpus (§V-A) and dots → topology.
target_sources(orator_rig PRIVATE
  articulation_parameters.cpp
  articulation_targets.cpp
  articulation_trajectory.cpp
  articulation_model.cpp
  capture_dots.cpp
  capture_sentences.cpp
  capture_corpus.cpp
  capture_csv.cpp
  capture_io.cpp
  dots_to_topology.cpp
)
# Visemes (§V-B), personalised visemes (§V-C) and the rig model file.
target_sources(orator_rig PRIVATE
  viseme_statistics.cpp
  personalised_visemes.cpp
  component_correlation.cpp
  rig_model.cpp
  rig_model_builder.cpp
  rig_model_encoding.cpp
  rig_model_io.cpp
)
