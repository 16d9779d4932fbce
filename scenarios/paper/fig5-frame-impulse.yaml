# Paper Fig. 5 (§4(2)): rigid-frame concrete structure under a horizontal impulsive force.
# Expect cracks at the foot of the columns first, then at the beam–column joints (notes at the end).
name: Rigid concrete frame under a horizontal impulse (paper Fig. 5)
seed: 1                          # mdem: any seed; a lattice packing uses none
structure:
  template: frame                # paper: a one-bay rigid frame on supporting ground elements
  span: 3.0 m                    # mdem: a storey-sized bay (paper: not stated)
  height: 3.0 m                  # mdem: a storey, footing top to beam top (paper: not stated)
  column_width: 0.3 m            # mdem: a usual column, six discs wide (paper: not stated)
  beam_depth: 0.3 m              # mdem: as the columns, so the joints are neither weak nor strong
  footing_height: 0.2 m          # mdem: a footing strip under both columns (paper: "supporting ground elements", no footing stated)
  thickness: 0.3 m               # mdem: the out-of-plane slice the forces and masses are per
  packing: {kind: triangular, diameter: 50 mm}  # paper: discs on a regular lattice; mdem: 50 mm, the size the C30 lattice material was calibrated at
materials:
  # mdem: C30/37 (Eurocode 2), calibrated on this 50 mm lattice (paper: "concrete", no grade).
  concrete: ../../materials/c30-triangular.material.yaml
load:
  gravity: on                    # paper: eq. 9's −m·g
  gravity_ramp: 20 ms            # mdem: gravity rises over 20 ms so the frame settles without a jolt
  # mdem: the slab on the beam, 1 t over this 0.3 m slice, a rigid cap (paper: no mass). With 2 t the
  # lattice-calibrated C30 (f'c 30 MPa, f_t 2.9 MPa on this lattice) cracks through the beam near
  # mid-span during the pulse as well; the material adapted from the random calibration had been
  # about three times as cohesive.
  top_mass: 1000 kg
  # paper: a horizontal impulsive force as the direct action of acceleration on every element
  # (eq. 8, "apply: body"); mdem: its shape (half sine), size (1.5 g), length (50 ms) and start.
  ground_motion: {apply: body, kind: impulse, shape: half_sine, amplitude: 1.5 g, duration: 50 ms, start: 30 ms}
duration: 0.3 s                  # mdem: the pulse and 0.22 s of free vibration after it
damping: {ratio: 0.02, frequency: 5 Hz}  # mdem: 2% mass-proportional damping at 5 Hz (paper: eq. 1's C, no value)
output: {frames_every: 5 ms, series_every: 0.2 ms}  # mdem: 60 frames for the stage figures
# Key by key, "paper" marks what §4(2) says; everything else is mdem's choice, because the paper
# states no size, strength, mass, pulse or duration for this model. The paper: shear cracks at the
# foot of the frame in stage 2, the frame separated from the ground elements in stage 3, then
# concentrated fractures at the beam–column connections in stages 3 and 4.
