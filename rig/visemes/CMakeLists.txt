# Viseme Space (§V): the ICA chain of §V-B (centring, PCA, sphering, FastICA). docs/viseme-space.md.
target_sources(orator_rig PRIVATE
  sample_moments.cpp
  amari_index.cpp
  fast_ica.cpp
  deformation_pca.cpp
  viseme_space.cpp
)
# The synthetic speech capture corpus (§V-A) and dots → topology.
