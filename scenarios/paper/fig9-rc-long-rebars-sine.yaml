# Paper Fig. 9 (model 1): RC pier with rebars over the full height, sine of 980 gal and
# 0.2 s period. The paper's bars are stiff discs of E = 15 × E_c;
# here they are bars by diameter and grade (values below: paper or mdem, key by key). Expect cracks along the bars and crossing shear
# cracks between them.
name: RC pier, long rebars, 980 gal sine (paper Fig. 9)
seed: 1
structure:
  template: rc_pier
  width: 1.0 m
  height: 3.0 m
  thickness: 0.5 m
  packing: {kind: triangular, diameter: 50 mm}
  # paper: two bars, long; cover, bar size and steel not stated. mdem: cover 125 mm, 4 Ø25 B500B per
  # layer in the 0.5 m slice (ρ_l = 0.785 %), the bars the paper's E = 15·E_c stood for.
  rebars: {length: long, count: 2, cover: 125 mm, bar_diameter: 25 mm, bars_per_layer: 4, steel: B500B}
materials:
  concrete: ../../materials/c30-triangular.material.yaml
load:
  gravity: on
  gravity_ramp: 20 ms
  top_mass: 35000 kg            # mdem: the deck the pier carries (35 t over this 0.5 m slice), a rigid cap
  ground_motion: {apply: support, kind: sine, amplitude: 980 gal, period: 0.2 s, cycles: 5, ramp_cycles: 1}
duration: 1.0 s
damping: {ratio: 0.02, frequency: 5 Hz}
output: {frames_every: 10 ms, series_every: 0.5 ms}
