# A back-lit rig for issue 16's translucency close-ups: a small, strong softbox behind the
# head on the camera's side, so that it shines through the ear's rim and the nostrils' wings,
# a weak warm fill from the front, and a dark cyclorama. Powers in W, colours from colour
# temperatures (docs/shot-format.md).
- type: rect
  name: back               # 20 × 20 cm, 70 cm behind the head, a little above the ear
  position: [25, 8, -70]
  look_at: [7, -2, -4]
  size: [20, 20]
  power: 30
  temperature: 5600
- type: rect
  name: fill               # a large dim card at the camera's side
  position: [90, 0, 60]
  look_at: [0, 0, 0]
  size: [100, 100]
  power: 0.6
  temperature: 4300
- type: environment
  name: cyclorama
  color: [0.01, 0.01, 0.012]
