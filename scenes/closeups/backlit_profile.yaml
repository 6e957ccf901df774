# Issue 16's translucency close-up: the designed head in profile against a back light, so the
# light comes through the ear's rim and the nostril's wing (subsurface skin). Format:
# docs/shot-format.md.
orator: 1

camera:
  position: [62, -2, 26]
  look_at: [2, -3, 0]
  focal_length_mm: 60
  sensor_width_mm: 36
  f_stop: 8

lights: ../lights/backlight.yaml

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
  path: ../../renders/closeups/backlit_profile.####.exr
  preview: true
  display: sRGB
  view: ACES 1.0 - SDR Video
