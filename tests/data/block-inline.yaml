# A small lattice block between platens with inline micro-parameters (tests and examples).
name: inline block compression
seed: 3
structure:
  template: block
  nx: 12
  nz: 20
  diameter: 10 mm
  thickness: 0.1 m
  support: platens
materials:
  concrete:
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
load:
  gravity: off
  platen: {velocity: 0.5 m/s}
duration: 0.4 ms
output: {frames_every: 0.1 ms, series_every: 10 us}
