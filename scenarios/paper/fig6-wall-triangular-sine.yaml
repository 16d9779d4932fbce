# Paper Fig. 6 (model 1): masonry concrete wall, elements on equilateral triangles, under a
# sinusoidal horizontal motion. Expect shear cracks that cross when the load reverses.
name: Masonry wall, triangular packing, sine (paper Fig. 6)
seed: 1                          # mdem: any seed; a lattice packing uses none
structure:
  template: wall                 # paper: a wall on supporting ground elements
  width: 3.0 m                   # mdem: a storey-sized panel, 50 discs (paper: not stated)
  height: 2.4 m                  # mdem: a storey, 40 disc rows (paper: not stated)
  thickness: 0.2 m               # mdem: a one-brick wall, the slice forces and masses are per
  packing: {kind: triangular, diameter: 60 mm}  # paper: "the centers of the elements are equilateral triangles"; mdem: 60 mm, the masonry lattice's calibration size
materials:
  # paper: "masonry concrete", no strengths; mdem: brick masonry E 6 GPa, f'c 8 MPa, f_t 0.5 MPa,
  # 1800 kg/m³ (materials/brick-masonry-triangular.mix.yaml), calibrated on this 60 mm lattice.
  wall: ../../materials/brick-masonry-triangular.material.yaml
load:
  gravity: on                    # paper: eq. 9's −m·g
  gravity_ramp: 20 ms            # mdem: gravity rises over 20 ms so the wall settles without a jolt
  top_mass: 10000 kg             # mdem: the floor the wall carries, 10 t over this 0.2 m slice, a rigid cap (paper: no mass)
  # paper: a sinusoidal horizontal force, input at the supporting elements "as in earthquake
  # loading" (§2(4)); its amplitude and period for the walls are not stated: mdem takes the 980 gal
  # and 0.2 s the paper gives for its RC piers (§4(4)), 5 cycles, the first a ramp (mdem).
  ground_motion: {apply: support, kind: sine, amplitude: 980 gal, period: 0.2 s, cycles: 5, ramp_cycles: 1}
duration: 1.0 s                  # mdem: the five cycles (paper: not stated)
damping: {ratio: 0.02, frequency: 5 Hz}  # mdem: 2% mass-proportional damping at the input's 5 Hz (paper: eq. 1's C, no value)
output: {frames_every: 10 ms, series_every: 0.5 ms}  # mdem: 100 frames for the stage figures
