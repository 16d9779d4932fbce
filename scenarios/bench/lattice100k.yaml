# Benchmark case: a triangular lattice of ~10⁵ discs (316 × 316, 10 mm) crushed between platens,
# the "10⁵ lattice" of docs/performance.md run through `mdem run` (bench/threads_competition.sh),
# so that the thread governor of a whole run is timed. Inline micro-parameters.
name: bench — lattice block, 1e5 discs, platen compression
seed: 3
structure:
  template: block
  nx: 316
  nz: 316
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
duration: 2 ms
output: {frames_every: 1 ms, series_every: 0.1 ms}
