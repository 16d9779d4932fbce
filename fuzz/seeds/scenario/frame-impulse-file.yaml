name: small frame, impulse, material from a file
seed: 1
structure:
  template: frame
  span: 0.6 m
  height: 0.6 m
  column_width: 0.1 m
  beam_depth: 0.1 m
  footing_height: 0.05 m
  footing_overhang: 0.05 m
  thickness: 0.3 m
  packing: {kind: triangular, diameter: 25 mm}
  ground: {rows: 2, margin: 50 mm, diameter: 30 mm}
materials:
  concrete: {file: ../../fuzz/seeds/material/fuzz-c30.material.yaml, stiffness_scale: 2}
load:
  gravity: 9.81 m/s2
  gravity_ramp: 20 ms
  ground_motion: {apply: body, kind: impulse, shape: triangular, amplitude: 3 g, duration: 50 ms, start: 30 ms, direction: z}
duration: 0.3 s
damping: {ratio: 0.02, frequency: 5 Hz}
output: {frames_every: 5 ms, series_every: 0.2 ms}
