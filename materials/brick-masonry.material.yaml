# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "brick masonry"
micro:
  density: 1800 kg/m3
  packing_fraction: 0.8216539605
  kn_contact: 83721065.57 N/m
  ks_contact: 43621463.52 N/m
  kn_pore: 334884262.3 N/m
  ks_pore: 174485854.1 N/m
  alpha: 1.5
  beta: 1.000043765
  cohesion: 1474.195297 N
  softening_opening: 0.0001057594349 m
  pore_friction: 0.5
  contact_friction: 0.5
  dashpot_ratio: 0.5
calibrated_at:
  thickness: 0.1 m
  mean_diameter: 0.007453723415 m
  min_diameter: 0.005001224352 m
  max_diameter: 0.009995618812 m
  packing: random
  plane: plane_stress
  specimen: {width: 0.1 m, height: 0.2 m}
  seeds: [1, 2, 3]
derivation:
  vp: 1846.634689 m/s
  vs: 1203.858531 m/s
  bond_density: 3.531553132
  pore_share: 0.8
  shear_ratio: 0.5210333054
  stiffness_scale: 1.047148261
  strain_limit: 4.376465689e-05
  cohesion_ratio: 13.49470768
  crack_factor: 0.3671998101
target:
  youngs_modulus: 6000000000 Pa
  poisson_ratio: 0.15
  compressive_strength: 8000000 Pa
  tensile_strength: 500000 Pa
  fracture_energy: 106.1399938 J/m2
measured:
  youngs_modulus: 5999874908 Pa
  poisson_ratio: 0.2210195927
  compressive_strength: 8022327.525 Pa
  tensile_strength: 503299.1011 Pa
  strain_at_peak: 0.001455918489
  fracture_energy: 108.4729944 J/m2
  fracture_energy_std: 7.028078546 J/m2
  youngs_modulus_std: 125771576.5 Pa
  poisson_ratio_std: 0.001902872019
  compressive_strength_std: 369755.5104 Pa
  tensile_strength_std: 20934.64236 Pa
  strain_at_peak_std: 0.0001505724156
  tensile_modulus: 5316358467 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 13
  fit_evaluations: 5
  simulations: 154
  threads: 2
  wall_time: 761.2044362 s
  objective: 5.101840434e-05
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 12.24740673, high: 101.723564}
  rate_change_compression: 0.001810435362
  rate_change_tension: 0.008190116348
  note: ""
curves:
  - "brick-masonry.curves.csv"
  - "brick-masonry.curves.h5"
