# Paper Fig. 8 (model 3): the triangular masonry wall inside a strong concrete frame, no
# joint between wall and frame. Expect cracks in the bottom of the wall and large cracks
# at the boundary between the columns and the wall.
name: Masonry wall in a concrete frame, sine (paper Fig. 8)
seed: 1
structure:
  template: framed_wall
  span: 3.6 m
  height: 3.0 m
  column_width: 0.3 m
  beam_depth: 0.3 m
  thickness: 0.2 m
  packing: {kind: triangular, diameter: 60 mm}
  wall_frame_joint: none
materials:
  wall: ../../materials/brick-masonry-triangular.material.yaml
  concrete: ../../materials/c30-triangular.material.yaml
load:
  gravity: on
  gravity_ramp: 20 ms
  top_mass: 10000 kg            # the floor the wall carries (10 t over this 0.2 m slice)
  ground_motion: {apply: support, kind: sine, amplitude: 980 gal, period: 0.2 s, cycles: 5, ramp_cycles: 1}
duration: 1.0 s
damping: {ratio: 0.02, frequency: 5 Hz}
output: {frames_every: 10 ms, series_every: 0.5 ms}
