# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "C16/20"
micro:
  density: 2400 kg/m3
  packing_fraction: 0.8216539605
  kn_contact: 441611069.7 N/m
  ks_contact: 147203689.9 N/m
  kn_pore: 1766444279 N/m
  ks_pore: 588814759.6 N/m
  alpha: 1.5
  beta: 1.000037325
  cohesion: 4042.959571 N
  softening_opening: 3.126674461e-05 m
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
  vp: 3523.236359 m/s
  vs: 2228.290326 m/s
  bond_density: 3.531553132
  pore_share: 0.8
  shear_ratio: 0.3333333333
  stiffness_scale: 1.090610459
  strain_limit: 3.732495795e-05
  cohesion_ratio: 8.22672264
  crack_factor: 0.3755540877
target:
  youngs_modulus: 2.86e+10 Pa
  poisson_ratio: 0.2
  compressive_strength: 24000000 Pa
  tensile_strength: 1904881.262 Pa
  strain_at_peak: 0.00187
  fracture_energy: 129.3483472 J/m2
measured:
  youngs_modulus: 2.86075297e+10 Pa
  poisson_ratio: 0.3599646322
  compressive_strength: 24240566.51 Pa
  tensile_strength: 1878829.736 Pa
  strain_at_peak: 0.0009258345052
  fracture_energy: 136.4875859 J/m2
  fracture_energy_std: 16.37766983 J/m2
  youngs_modulus_std: 458962463.3 Pa
  poisson_ratio_std: 0.02571254898
  compressive_strength_std: 2165909.048 Pa
  tensile_strength_std: 85272.7849 Pa
  strain_at_peak_std: 6.850664987e-05
  tensile_modulus: 2.636854092e+10 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 17
  fit_evaluations: 7
  simulations: 135
  threads: 2
  wall_time: 331.3983549 s
  objective: 0.0002891034556
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 8.039632022, high: 16.0353065}
  rate_change_compression: 0.001435312314
  rate_change_tension: 0.003950289383
  note: ""
curves:
  - "c16.curves.csv"
  - "c16.curves.h5"
