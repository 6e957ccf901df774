# Materials: one file each behind materials/material.h, plus the GGX and Fresnel pieces that the
# rough conductor and the rough dielectric share.
target_sources(orator_renderer PRIVATE
  diffuse_material.cpp
  rough_conductor.cpp
  rough_dielectric.cpp
  subsurface_material.cpp
  chandrasekhar_h.cpp
  image_texture.cpp
  microfacet_ggx.cpp
  fresnel.cpp
  microfacet_albedo.cpp
)
