name: small random wall, sine at the supports
seed: 7
structure:
  template: wall
  width: 0.5 m
  height: 0.4 m
  thickness: 0.2 m
  packing: {kind: random, min_diameter: 30 mm, max_diameter: 50 mm}
  ground: {rows: 1}
materials:
  wall: ../../fuzz/seeds/material/fuzz-c30.material.yaml
load:
  gravity: on
  ground_motion: {apply: support, kind: sine, amplitude: 980 gal, period: 0.2 s, cycles: 5, ramp_cycles: 1, scale: 0.5}
duration: 1.0 s
output: {frames_every: 10 ms, series_every: 0.5 ms}
