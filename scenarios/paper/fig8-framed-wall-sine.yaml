# Paper Fig. 8 (model 3): the triangular masonry wall inside a strong concrete frame. Expect cracks
# in the bottom of the wall, large cracks between the columns and the bottom wall, the right column's
# foot broken (paper §4(3); why this file differs from the first version: docs/scenarios.md).
name: Masonry wall in a concrete frame, sine (paper Fig. 8)
seed: 1                          # mdem: any seed; a lattice packing uses none
structure:
  template: framed_wall          # paper: "the same element arrangement as model 1, but the wall is surrounded by a strong concrete frame"
  span: 3.6 m                    # mdem: Fig. 6's 3.0 m wall between two 0.3 m columns (paper: not stated)
  height: 3.0 m                  # mdem: a storey, the wall 2.7 m under the beam (paper: not stated)
  column_width: 0.3 m            # mdem: a usual column, five discs wide (paper: not stated)
  beam_depth: 0.3 m              # mdem: as the columns (paper: not stated)
  thickness: 0.2 m               # mdem: as Fig. 6's wall, the slice forces and masses are per
  packing: {kind: triangular, diameter: 60 mm}  # paper: model 1's lattice; mdem: 60 mm, the masonry lattice's calibration size
  # paper: "No special joint effects between walls and columns (such as reinforcement)", and large
  # cracks at that boundary. A crack is a broken pore-spring, so the boundary is the infill's own
  # mortar: bonded, and a joint takes the weaker of its two materials (solver/pair_params.cpp), here
  # the masonry's. `none` built no spring there: the wall only touched the frame and nothing could
  # crack at the boundary (docs/scenarios.md).
  wall_frame_joint: bonded
materials:
  # paper: "masonry concrete", no strengths; mdem: brick masonry E 6 GPa, f'c 8 MPa, f_t 0.5 MPa,
  # 1800 kg/m³ (materials/brick-masonry-triangular.mix.yaml), calibrated on this 60 mm lattice.
  wall: ../../materials/brick-masonry-triangular.material.yaml
  # paper: a "strong concrete frame", no grade; mdem: C30/37 (Eurocode 2) calibrated on a 50 mm
  # lattice, its cohesion scaled to these 60 mm discs (the run warns).
  concrete: ../../materials/c30-triangular.material.yaml
load:
  gravity: on                    # paper: eq. 9's −m·g
  gravity_ramp: 20 ms            # mdem: gravity rises over 20 ms so the frame settles without a jolt
  top_mass: 10000 kg             # mdem: the floor, as Fig. 6's (10 t over this 0.2 m slice), a rigid cap on the beam (paper: no mass)
  # paper: a sinusoidal horizontal force at the supporting elements; no amplitude or period is stated
  # for the walls, and of Fig. 8: "When the external vibrational force is very strong, fracture
  # sometimes occurs in the frame as well ... the bottom of the right frame column also has been
  # destroyed". mdem: the RC piers' period 0.2 s (§4(4)) and 1.5 × their 980 gal. The frame-braced
  # wall moves with the ground and cracks once the base shear reaches 184–192 kN; 980 gal gives
  # 150 kN and no crack, 1225 gal none to 0.5 s, 1325 gal and more crack (docs/scenarios.md).
  # 5 cycles, the first a ramp (mdem, as Figs. 6 and 7).
  ground_motion: {apply: support, kind: sine, amplitude: 1470 gal, period: 0.2 s, cycles: 5, ramp_cycles: 1}
duration: 1.0 s                  # mdem: the five cycles (paper: not stated)
damping: {ratio: 0.02, frequency: 5 Hz}  # mdem: 2% mass-proportional damping at the input's 5 Hz (paper: eq. 1's C, no value)
output: {frames_every: 10 ms, series_every: 0.5 ms}  # mdem: 100 frames for the stage figures
