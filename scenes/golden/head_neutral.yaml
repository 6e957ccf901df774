# Golden-image shot: the designed head, neutral, under the studio rig, with its subsurface and
# textured skin, eyes and corneas (issue 16). Its reference render is
# golden_images/head_neutral.exr (see golden_images/README.md for how it is made and compared).
orator: 1

camera:
  position: [0, -2.5, 54]
  look_at: [0, -3.5, 8]
  focal_length_mm: 85

lights: ../lights/studio.yaml

character:
  head: template
  face: {sex: 0.35, age: 34, weight: 0.45}
  subdivision: 2

render:
  resolution: [160, 90]
  samples_per_pixel: 256
  seed: 1
  frames: 1
  clamp: 1.0          # as the materials shot: keeps rare bright paths (the corneas' caustics)
                      # from making the noise too heavy-tailed for the statistical comparison

output:
  path: ../../renders/golden/head_neutral.exr
  preview: true
