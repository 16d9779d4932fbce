# The demo: an RC pier (long rebars) under the 1940 El Centro record (Imperial Valley,
# Array #9, 180°, PGA 0.313 g) applied at its supporting ground elements, whole record.
name: RC pier under El Centro 1940 (IELC180), scaled to 0.5 g
seed: 1
structure:
  template: rc_pier
  width: 1.0 m
  height: 3.0 m
  thickness: 0.5 m
  packing: {diameter: 100 mm}   # random, C30's 5–10 mm grading scaled to a 100 mm mean (67–134 mm); coarse, so the whole record runs in minutes
  # Two layers (one near each face) of 4 Ø25 B500B bars in the 0.5 m slice: 1963 mm² per layer,
  # longitudinal ratio 0.785 %. Each layer is a line of rebar discs: concrete with the bars in it.
  rebars: {length: long, count: 2, cover: 150 mm, bar_diameter: 25 mm, bars_per_layer: 4, steel: B500B}
  # Stirrups, 2 legs of Ø10 every 150 mm (ρ_w 0.21 %): V_s = A_sw·f_y·0.9d/s = 157 mm² · 500 MPa ·
  # 0.765 m / 0.15 m = 400 kN against M_n/H ≈ 330 kN, so that flexure governs (mdem's choice; built
  # as a line of rebar discs every 300 mm at these 100 mm discs, docs/method.md "Stirrups").
  stirrups: {bar_diameter: 10 mm, legs: 2, spacing: 150 mm, steel: B500B}
materials:
  concrete: ../materials/c30.material.yaml        # calibrated on a random packing (softening, G_f fitted)
load:
  gravity: on
  gravity_ramp: 50 ms
  top_mass: 35000 kg            # the deck the pier carries (35 t over this 0.5 m slice): a rigid cap of the top two disc sizes
  ground_motion:
    apply: support
    kind: record
    file: ../records/data/ElCentro1940_IELC180.AT2
    scale_to_pga: 0.5 g
duration: 40 s
damping: {ratio: 0.02, frequency: 5 Hz}
output: {frames_every: 0.2 s, series_every: 5 ms}
