# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "C30/37"
micro:
  density: 2400 kg/m3
  packing_fraction: 0.8198958442
  kn_contact: 482182391.9 N/m
  ks_contact: 179674634.6 N/m
  kn_pore: 1928729568 N/m
  ks_pore: 718698538.4 N/m
  alpha: 1.5
  beta: 1.000144331
  cohesion: 6974.173337 N
  pore_friction: 0.5
  contact_friction: 0.5
  dashpot_ratio: 0.5
calibrated_at:
  thickness: 0.1 m
  mean_diameter: 0.007463859676 m
  min_diameter: 0.005001224352 m
  max_diameter: 0.009998390619 m
  packing: random
  plane: plane_stress
  specimen: {width: 0.1 m, height: 0.2 m}
  seeds: [1, 2, 3, 4, 5]
derivation:
  vp: 3784.562943 m/s
  vs: 2393.567769 m/s
  bond_density: 3.556503845
  pore_share: 0.8
  shear_ratio: 0.3726279466
  stiffness_scale: 1.039323352
  strain_limit: 0.0001443308597
  cohesion_ratio: 3.356593386
target:
  youngs_modulus: 3.3e+10 Pa
  poisson_ratio: 0.2
  compressive_strength: 30000000 Pa
  tensile_strength: 2900000 Pa
  strain_at_peak: 0.0022
measured:
  youngs_modulus: 3.297860227e+10 Pa
  poisson_ratio: 0.2011722962
  compressive_strength: 30568072.13 Pa
  tensile_strength: 2936668.515 Pa
  strain_at_peak: 0.001069409034
  youngs_modulus_std: 529870544.4 Pa
  poisson_ratio_std: 0.01129672812
  compressive_strength_std: 4224802.808 Pa
  tensile_strength_std: 146190.2882 Pa
  strain_at_peak_std: 0.0001565371922
  tensile_modulus: 2.929543598e+10 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 10
  fit_evaluations: 8
  simulations: 125
  threads: 2
  wall_time: 180.2801181 s
  objective: 0.0005097687025
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 4.865058761, high: 19.10239065}
  rate_change_compression: 0.01195075235
  rate_change_tension: 0.002681312715
  note: ""
curves:
  - "c30.curves.csv"
  - "c30.curves.h5"
