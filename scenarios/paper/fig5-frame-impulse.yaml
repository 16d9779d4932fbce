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
  concrete: ../../materials/c30.material.yaml
load:
  gravity: on
  gravity_ramp: 20 ms
  top_mass: 2000 kg             # slab on the beam (2 t over this 0.3 m slice)
  ground_motion: {apply: body, kind: impulse, shape: half_sine, amplitude: 1.5 g, duration: 50 ms, start: 30 ms}
duration: 0.3 s
damping: {ratio: 0.02, frequency: 5 Hz}
output: {frames_every: 5 ms, series_every: 0.2 ms}
