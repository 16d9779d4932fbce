# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "C30/37"
micro:
  density: 2400 kg/m3
  packing_fraction: 0.8216539605
  kn_contact: 488895845.8 N/m
  ks_contact: 178955067.4 N/m
  kn_pore: 1955583383 N/m
  ks_pore: 715820269.8 N/m
  alpha: 1.5
  beta: 1.000066063
  cohesion: 4803.846752 N
  softening_opening: 2.269988979e-05 m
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
  vp: 3784.562943 m/s
  vs: 2393.567769 m/s
  bond_density: 3.531553132
  pore_share: 0.8
  shear_ratio: 0.3660392474
  stiffness_scale: 1.046401003
  strain_limit: 6.606323089e-05
  cohesion_ratio: 4.988611956
  crack_factor: 0.382585363
target:
  youngs_modulus: 3.3e+10 Pa
  poisson_ratio: 0.2
  compressive_strength: 30000000 Pa
  tensile_strength: 2900000 Pa
  strain_at_peak: 0.0022
  fracture_energy: 134.6494817 J/m2
measured:
  youngs_modulus: 3.299731237e+10 Pa
  poisson_ratio: 0.2348797369
  compressive_strength: 29527062.97 Pa
  tensile_strength: 2956843.094 Pa
  strain_at_peak: 0.000994067075
  fracture_energy: 134.4550354 J/m2
  fracture_energy_std: 15.97817539 J/m2
  youngs_modulus_std: 665861467 Pa
  poisson_ratio_std: 0.003671452982
  compressive_strength_std: 1097449.142 Pa
  tensile_strength_std: 180656.7748 Pa
  strain_at_peak_std: 8.491534541e-05
  tensile_modulus: 2.959075164e+10 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 12
  fit_evaluations: 10
  simulations: 102
  threads: 2
  wall_time: 103.8696381 s
  objective: 0.00062930087
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 6.632544918, high: 18.34247466}
  rate_change_compression: 0.001072494985
  rate_change_tension: 0.002940506751
  note: ""
curves:
  - "c30.curves.csv"
  - "c30.curves.h5"
