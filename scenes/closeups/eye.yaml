# Issue 16's eye close-up: the designed head's left eye under the studio rig, 20 cm away: the
# iris under the clear cornea (n = 1.376), the wet sclera and the lids. Format:
# docs/shot-format.md.
orator: 1

camera:
  position: [5, 1, 22]
  look_at: [3.2, 0, 1.0]
  focal_length_mm: 100
  sensor_width_mm: 36
  f_stop: 0                  # a pinhole: at 20 cm a lens at f/16 keeps about 3 mm sharp

lights: ../lights/studio.yaml

character:
  head: template
  face: {sex: 0.35, age: 34, weight: 0.45}
  subdivision: 2

render:
  resolution: [960, 540]
  samples_per_pixel: 64
  seed: 7
  fps: 24

output:
  path: ../../renders/closeups/eye.####.exr
  preview: true
  display: sRGB
  view: ACES 1.0 - SDR Video
