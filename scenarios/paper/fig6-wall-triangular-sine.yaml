# Paper Fig. 6 (model 1): masonry concrete wall, elements on equilateral triangles, under a
# sinusoidal horizontal motion. Expect shear cracks that cross when the load reverses.
name: Masonry wall, triangular packing, sine (paper Fig. 6)
seed: 1
structure:
  template: wall
  width: 3.0 m
  height: 2.4 m
  thickness: 0.2 m
  packing: {kind: triangular, diameter: 60 mm}
materials:
  wall: ../../materials/brick-masonry-triangular.material.yaml
load:
  gravity: on
  gravity_ramp: 20 ms
  top_mass: 10000 kg            # the floor the wall carries (10 t over this 0.2 m slice)
  ground_motion: {apply: support, kind: sine, amplitude: 980 gal, period: 0.2 s, cycles: 5, ramp_cycles: 1}
duration: 1.0 s
damping: {ratio: 0.02, frequency: 5 Hz}
output: {frames_every: 10 ms, series_every: 0.5 ms}
