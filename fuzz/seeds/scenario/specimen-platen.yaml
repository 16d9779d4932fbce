name: small specimen between platens
seed: 2
structure:
  template: specimen
  width: 40 mm
  height: 80 mm
  thickness: 100 mm
  packing: {kind: triangular, diameter: 5 mm}
  platen_rows: 1
materials:
  specimen:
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
  platen: {velocity: 0.1 m/s}
duration: 1 ms
time_step: {safety: 0.5, factor: 1.0}
damping: {ratio: 0.0}
output: {frames_every: 0.25 ms, series_every: 10 us}
threads: 2
