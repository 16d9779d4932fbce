# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "B500 reinforcing steel"
micro:
  density: 7850 kg/m3
  packing_fraction: 0.8198958442
  kn_contact: 3792748623 N/m
  ks_contact: 411273480.5 N/m
  kn_pore: 1.517099449e+10 N/m
  ks_pore: 1645093922 N/m
  alpha: 1.5
  beta: 1.003783684
  cohesion: 42844231.26 N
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
  vp: 5291.264521 m/s
  vs: 3130.354306 m/s
  bond_density: 3.556503845
  pore_share: 0.8
  shear_ratio: 0.1084367886
  stiffness_scale: 1.180280943
  strain_limit: 0.003783683824
  cohesion_ratio: 100
target:
  youngs_modulus: 2e+11 Pa
  poisson_ratio: 0.3
  compressive_strength: 0 Pa   # not a target: tension only
  tensile_strength: 500000000 Pa
measured:
  youngs_modulus: 2.000270321e+11 Pa
  poisson_ratio: 0.2591142407
  compressive_strength: 0 Pa   # not a target: tension only
  tensile_strength: 501605639 Pa
  strain_at_peak: 0.002717493911
  youngs_modulus_std: 4212320910 Pa
  poisson_ratio_std: 0.01224783511
  compressive_strength_std: 0 Pa
  tensile_strength_std: 34689601.64 Pa
  strain_at_peak_std: 0.0001753889165
  tensile_modulus: 2.000270321e+11 Pa
fit:
  algorithm: "fixed point on beta and the stiffness scale (tension only)"
  evaluations: 2
  fit_evaluations: 2
  simulations: 30
  threads: 2
  wall_time: 15.37788978 s
  objective: 1.027928745e-05
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  rate_change_compression: 0
  rate_change_tension: 0.001491895699
  note: ""
curves:
  - "steel.curves.csv"
  - "steel.curves.h5"
