# Paper Fig. 4: one-axis compression fracture test of a concrete specimen under vertical
# constant-rate deformation. Expect cracks parallel to the load, most of them by tension.
name: Concrete specimen in uniaxial compression (paper Fig. 4)
seed: 1
structure:
  template: specimen
  width: 100 mm
  height: 200 mm
  thickness: 100 mm
  packing: {kind: random, min_diameter: 5 mm, max_diameter: 10 mm}
materials:
  concrete: ../../materials/c30.material.yaml
load:
  gravity: off
  platen: {velocity: 0.1 m/s}      # 0.5 /s strain rate: peak (≈ 0.1 % strain) after ≈ 2 ms
duration: 6 ms
damping: {ratio: 0.0}
output: {frames_every: 0.25 ms, series_every: 10 us}
