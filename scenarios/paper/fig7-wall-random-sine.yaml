# Paper Fig. 7 (model 2): the same masonry wall with a random packing, under a
# sinusoidal horizontal motion. Expect shear cracks that cross when the load reverses.
name: Masonry wall, random packing, sine (paper Fig. 7)
seed: 1                          # mdem: the random packing's seed
structure:
  template: wall                 # paper: the wall of model 1
  width: 3.0 m                   # mdem: as Fig. 6 (paper: not stated)
  height: 2.4 m                  # mdem: as Fig. 6 (paper: not stated)
  thickness: 0.2 m               # mdem: as Fig. 6
  # paper: "a random-packing model". mdem: the masonry's calibrated grading (5 to 10 mm around a
  # 7.46 mm mean) scaled to a 60 mm mean: random, 40.2 to 80.4 mm (docs/input-format.md, "Packing").
  packing: {diameter: 60 mm}
materials:
  # paper: "masonry concrete", no strengths; mdem: brick masonry E 6 GPa, f'c 8 MPa, f_t 0.5 MPa,
  # 1800 kg/m³ (materials/brick-masonry.mix.yaml), calibrated on its random packing.
  wall: ../../materials/brick-masonry.material.yaml
load:
  gravity: on                    # paper: eq. 9's −m·g
  gravity_ramp: 20 ms            # mdem: gravity rises over 20 ms so the wall settles without a jolt
  top_mass: 10000 kg             # mdem: the floor the wall carries, 10 t over this 0.2 m slice, a rigid cap (paper: no mass)
  # paper: a sinusoidal horizontal force at the supporting elements, amplitude and period not
  # stated for the walls; mdem: the RC piers' 980 gal and 0.2 s (§4(4)), 5 cycles, the first a ramp.
  # Fig. 7-2 follows one half period of it.
  ground_motion: {apply: support, kind: sine, amplitude: 980 gal, period: 0.2 s, cycles: 5, ramp_cycles: 1}
duration: 1.0 s                  # mdem: the five cycles (paper: not stated)
damping: {ratio: 0.02, frequency: 5 Hz}  # mdem: 2% mass-proportional damping at the input's 5 Hz (paper: eq. 1's C, no value)
output: {frames_every: 10 ms, series_every: 0.5 ms}  # mdem: 100 frames for the stage figures
