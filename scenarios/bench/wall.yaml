# Benchmark case: the random-packed masonry wall of paper Fig. 7 at ~2·10⁴ discs under a
# strong sine, so that it cracks and makes many new contacts while it is timed.
name: bench — random wall, 20k discs, sine
seed: 1
structure:
  template: wall
  width: 3.0 m
  height: 2.4 m
  thickness: 0.2 m
  packing: {kind: random, min_diameter: 14 mm, max_diameter: 22 mm}
materials:
  wall:
    density: 1900 kg/m3
    packing_fraction: 0.82
    kn_pore: 1.0e9 N/m
    ks_pore: 0.33e9 N/m
    kn_contact: 1.0e9 N/m
    ks_contact: 0.33e9 N/m
    alpha: 1.05
    beta: 1.00005
    cohesion: 300 N
    pore_friction: 0.5
    contact_friction: 0.5
    dashpot_ratio: 0.05
load:
  gravity: on
  top_mass: 20000 kg
  ground_motion: {apply: support, kind: sine, amplitude: 2 g, period: 0.1 s, cycles: 10}
duration: 1.0 s
output: {frames_every: 10 ms, series_every: 0.5 ms}
