name: small framed wall, sine for a duration
structure:
  template: framed_wall
  span: 0.8 m
  height: 0.6 m
  column_width: 0.1 m
  beam_depth: 0.1 m
  thickness: 0.2 m
  packing: {kind: triangular, diameter: 40 mm}
  wall_frame_joint: bonded
materials:
  wall:
    density: 2400 kg/m3
    kn_pore: 1.6e9 N/m
    ks_pore: 0.6e9 N/m
    kn_contact: 1.6e9 N/m
    ks_contact: 0.6e9 N/m
    alpha: 1.05
    beta: 1.0004
    cohesion: 800 N
    pore_friction: 0.5
    contact_friction: 0.5
    dashpot_ratio: 0.05
  default: ../../fuzz/seeds/material/fuzz-c30.material.yaml
load:
  gravity: yes
  ground_motion: {apply: support, kind: sine, amplitude: -0.3 g, period: 100 ms, duration: 0.5 s, baseline: no}
duration: 0.6 s
output: {frames_every: 10 ms}
