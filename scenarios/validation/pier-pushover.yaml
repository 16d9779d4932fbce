# Monotonic pushover of a cantilever RC pier (issue 14's section-analysis check, docs/validation.md):
# 1.0 m deep (bending direction) × 0.5 m slice, 3.0 m to the top, C30, two layers of bars at
# 75 mm cover, longitudinal ratio 0.5 % (2 × 1250 mm²), axial load ratio N/(f_c·b·h) = 0.05
# (761 kN at the base: 677 kN from the actuator, the rest the deck's and the pier's weight).
# All values are mdem's choice (the paper has no pushover); they match the validation cases.
name: RC pier pushover, rho 0.5 %, N 0.05 fc b h
seed: 1
structure:
  template: rc_pier
  width: 1.0 m
  height: 3.0 m
  thickness: 0.5 m
  packing: {diameter: 100 mm}
  rebars: {length: long, count: 2, cover: 75 mm, bar_diameter: 20 mm, bars_per_layer: 3.979, steel: B500B}
  # Stirrups so that flexure governs in all four cases (capacity design for the strongest, M_n/H
  # = 1183 kN: A_sw/s = V/(f_y·0.9·d) = 284 mm² per 100 mm): 2 legs of Ø14 every 100 mm.
  stirrups: {bar_diameter: 14 mm, legs: 2, spacing: 100 mm, steel: B500B}
materials:
  concrete: ../../materials/c30.material.yaml
load:
  gravity: on
  gravity_ramp: 0.1 s
  top_mass: 5000 kg
  pushover: {axial_load: 677 kN, speed: 20 mm/s, drift: 3 %, start: 0.3 s}
duration: 4.8 s
damping: {ratio: 0.05, frequency: 5 Hz}
output: {frames_every: 0.1 s, series_every: 5 ms}
