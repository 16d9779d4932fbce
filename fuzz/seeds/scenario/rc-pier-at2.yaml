name: small RC pier under a PEER AT2 record
seed: 1
structure:
  template: rc_pier
  width: 0.3 m
  height: 0.9 m
  thickness: 0.5 m
  packing: {kind: random, min_diameter: 40 mm, max_diameter: 60 mm}
  rebars: {length: short, count: 3, cover: 60 mm, diameter: 30 mm, anchored: false, bar_diameter: 12 mm, spacing: 150 mm, steel: B500C}
  ground: {rows: 3, margin: 0 m}
materials:
  concrete: ../../fuzz/seeds/material/fuzz-c30.material.yaml
load:
  gravity: on
  gravity_ramp: 50 ms
  ground_motion:
    apply: support
    kind: record
    file: ../../records/data/ElCentro1940_IELC180.AT2
    scale_to_pga: 0.5 g
duration: 40 s
damping: {ratio: 0.02, frequency: 5 Hz}
output: {frames_every: 0.2 s, series_every: 5 ms}
