# Cylindrical scans (§III-B input): the data type, EXR files, mesh scans (OBJ, PLY) and the
# synthetic population's scans. docs/scan-format.md.
target_sources(orator_rig PRIVATE
  cylindrical_scan.cpp
  mesh_scanning.cpp
  synthetic_skin_texture.cpp
  scan_synthesis.cpp
  scan_exr_io.cpp
  ply_reader.cpp
  scan_loading.cpp
  scan_ground_truth.cpp
)
