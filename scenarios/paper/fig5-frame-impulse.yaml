# Paper Fig. 5: rigid-frame concrete structure under a horizontal impulsive force.
# Expect shear cracks at the foot of the columns first, then at the beam–column joints.
name: Rigid concrete frame under a horizontal impulse (paper Fig. 5)
seed: 1
structure:
  template: frame
  span: 3.0 m
  height: 3.0 m
  column_width: 0.3 m
  beam_depth: 0.3 m
  footing_height: 0.2 m
  thickness: 0.3 m
  packing: {kind: triangular, diameter: 50 mm}
materials:
  concrete: ../../materials/c30-triangular.material.yaml
load:
  gravity: on
  gravity_ramp: 20 ms
  # Slab on the beam: 1 t over this 0.3 m slice. With 2 t the lattice-calibrated C30 (f'c 30 MPa,
  # f_t 2.9 MPa on this lattice) cracks through the beam near mid-span during the pulse as well;
  # the material adapted from the random calibration had been about three times as cohesive.
  top_mass: 1000 kg
  ground_motion: {apply: body, kind: impulse, shape: half_sine, amplitude: 1.5 g, duration: 50 ms, start: 30 ms}
duration: 0.3 s
damping: {ratio: 0.02, frequency: 5 Hz}
output: {frames_every: 5 ms, series_every: 0.2 ms}
