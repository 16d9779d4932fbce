# Tanaka & Park (1990) Unit 5: a published RC column test as a monotonic DEM pushover
# (issue 14 item 5, docs/validation.md "A published column test"). Run and compared with the
# measured envelope by `build/bench/mdem_bench_published_column` (bench/published_column.cpp).
#
# The test (PEER Structural Performance Database, rectangular test 22, "Tanaka and Park 1990,
# No. 5"; Tanaka, H. & Park, R. (1990), Effect of lateral confining reinforcement on the ductile
# behaviour of reinforced concrete columns, Research Report 90-2, Dept. of Civil Engineering,
# University of Canterbury): a 550 × 550 mm cantilever, lateral load 1650 mm above the base,
# f'c = 32 MPa, 12 D20 bars (f_y = 511 MPa, f_su = 675 MPa), 4 on each face, 40 mm clear cover to
# R12 ties at 110 mm (f_yt = 325 MPa), axial load 968 kN = 0.10·f'c·A_g, tested under cyclic
# lateral load; flexure failure. The SPD force is the column shear ("Shear provided", P-Δ type II).
#
# Key by key (T: the test's value, M: mdem's choice):
name: Tanaka & Park 1990 Unit 5 (PEER SPD rect. 22), monotonic pushover
seed: 1                                   # M
structure:
  template: rc_pier
  width: 550 mm                           # T: depth h in the bending direction
  # M: chosen so that the cap's centre of mass (where the actuator acts, the drift's height) is
  # at 1.65 m, the test's shear span L (the bench prints the height it got).
  height: 1.74 m
  thickness: 550 mm                       # T: the section width b is the slice thickness
  # M: 11 discs across the 550 mm depth: the coarsest that packs (90 mm leaves no cap; 70 mm gives
  # 124 discs held by 130 pore-springs, no solid); `--size` in the bench overrides it.
  packing: {diameter: 50 mm}
  # T: 12 D20, f_y 511 MPa, f_su 675 MPa, E 200 GPa (M: not in the SPD, the usual value).
  # T: cover = 40 mm clear cover + 12 mm tie + 10 mm half bar = 62 mm to the bar axis.
  # M: 4 layers of 3 bars. The test has 4 + 2 + 2 + 4 (4 bars on each extreme face, 2 more on each
  # side face at the third points); rc_pier takes one bar count for every layer, so the total
  # (3770 mm², ρ = 1.25%) is kept and spread evenly (section analysis in the bench: M_n 3% lower).
  # M: eps_u 10% (the SPD gives no rupture strain). long: the bars run the full height.
  rebars: {length: long, count: 4, cover: 62 mm, bar_diameter: 20 mm, bars_per_layer: 3,
           steel: {E: 200 GPa, f_y: 511 MPa, f_u: 675 MPa, eps_u: 0.10}}
  # T: R12 ties at 110 mm, 4 legs, f_yt 325 MPa, f_su,t 429 MPa (SPD entry). M: E 200 GPa and
  # eps_u 10% (not in the SPD). At 50 mm discs each tie is a line of rebar discs (lines every
  # 110 mm, docs/method.md "Stirrups"); the J-hooks and the ties' out-of-plane legs are not modelled.
  stirrups: {bar_diameter: 12 mm, legs: 4, spacing: 110 mm,
             steel: {E: 200 GPa, f_y: 325 MPa, f_u: 429 MPa, eps_u: 0.10}}
materials:
  # M: C30 (measured f'c 30.43 MPa, docs/calibration.md), 5% below the test's 32 MPa (< 15%).
  concrete: ../../materials/c30.material.yaml
load:
  gravity: on                             # M: the column's own weight (~12 kN) acts, as in the test
  gravity_ramp: 0.1 s                     # M
  top_mass: 500 kg                        # M: the cap the actuator drives (4.9 kN of the axial load)
  # T: 968 kN axial load = 963 kN here + the cap's 4.9 kN, constant and vertical (the DEM's
  # actuator force is then the column shear, the SPD's type II quantity).
  # M: monotonic (the test was cyclic), 10 mm/s, to 5% drift (the test reached 4.5%).
  pushover: {axial_load: 963 kN, speed: 10 mm/s, drift: 5 %, start: 0.3 s}
duration: 8.8 s                           # M: start + 5% × 1.70 m / 10 mm/s (the cap is at 1.65-1.67 m)
damping: {ratio: 0.05, frequency: 5 Hz}   # M: as scenarios/validation/pier-pushover.yaml
output: {frames_every: 0.2 s, series_every: 5 ms}
