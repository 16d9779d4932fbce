# Benchmark case: a specimen compressed through failure at a fast platen rate, so that the
# timed steps crack most pore-springs.
name: bench — specimen through failure
seed: 1
structure:
  template: specimen
  width: 100 mm
  height: 200 mm
  thickness: 100 mm
  packing: {kind: random, min_diameter: 1.5 mm, max_diameter: 3 mm}
materials:
  concrete:
    density: 2400 kg/m3
    packing_fraction: 0.82
    kn_pore: 1.2e9 N/m
    ks_pore: 0.4e9 N/m
    kn_contact: 1.2e9 N/m
    ks_contact: 0.4e9 N/m
    alpha: 1.05
    beta: 1.0001
    cohesion: 300 N
    pore_friction: 0.5
    contact_friction: 0.5
    dashpot_ratio: 0.05
load:
  gravity: off
  platen: {velocity: 2 m/s}
duration: 3 ms
output: {frames_every: 0.25 ms, series_every: 10 us}
