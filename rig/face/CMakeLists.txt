# Face Space (§IV-A) over a synthetic population, and the projection onto the reference faces
# (§IV-C). docs/face-space.md.
target_sources(orator_rig PRIVATE
  face_shaping.cpp
  population.cpp
  principal_components.cpp
  face_space.cpp
  texture_image.cpp
  texture_extraction.cpp
  texture_space.cpp
  attribute_sliders.cpp
  reference_projection.cpp
  face_model.cpp
  face_design.cpp
  part_placement.cpp
  jaw_hinges.cpp jaw_solver.cpp jaw_weights.cpp jaw_rig.cpp
  procrustes.cpp
)
