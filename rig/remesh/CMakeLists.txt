# The Remeshing Tool (§III-B): features found on a cylindrical scan, rough alignment, RBF
# interpolation, cylindrical projection, and the fitting report. docs/remeshing.md.
target_sources(orator_rig PRIVATE
  scan_channels.cpp
  range_curvature.cpp
  nose_tip_detection.cpp
  pupil_detection.cpp
  profile_detection.cpp
  skin_reference.cpp
  mouth_corner_detection.cpp
  brow_detection.cpp
  feature_detection.cpp
  feature_overrides.cpp
  rbf_network.cpp
  vertical_stretch.cpp
  rough_alignment.cpp
  range_refinement.cpp
  offset_extension.cpp
  cylindrical_projection.cpp
  template_reference.cpp
  remeshing.cpp
  remesh_summary.cpp
  fitting_report.cpp
  scan_file_remeshing.cpp
  remeshed_population.cpp
)
target_link_libraries(orator_rig PRIVATE yaml-cpp)
