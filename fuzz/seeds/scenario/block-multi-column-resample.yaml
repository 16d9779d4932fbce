name: block on the ground under one component of a multi-column record, resampled
seed: 0
structure: {template: block, nx: 6, nz: 4, diameter: 20 mm, thickness: 0.1 m, support: ground}
materials:
  block:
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
  ground_motion: {apply: support, kind: record, file: ../../fuzz/seeds/text/multi-column.csv, format: csv, unit: g, column: EW, resample: 5 ms, baseline: no}
duration: 2 ms
