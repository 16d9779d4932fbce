# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "C16/20"
micro:
  density: 2400 kg/m3
  packing_fraction: 0.8216539605
  kn_contact: 431305239.4 N/m
  ks_contact: 157872912.3 N/m
  kn_pore: 1725220958 N/m
  ks_pore: 631491649 N/m
  alpha: 1.5
  beta: 1.000037891
  cohesion: 3882.620605 N
  softening_opening: 3.359560368e-05 m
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
  shear_ratio: 0.3660352294
  stiffness_scale: 1.065158999
  strain_limit: 3.789117414e-05
  cohesion_ratio: 7.96835902
  crack_factor: 0.3941096411
target:
  youngs_modulus: 2.86e+10 Pa
  poisson_ratio: 0.2
  compressive_strength: 24000000 Pa
  tensile_strength: 1904881.262 Pa
  strain_at_peak: 0.00187
  fracture_energy: 129.3483472 J/m2
measured:
  youngs_modulus: 2.857812123e+10 Pa
  poisson_ratio: 0.3182929272
  compressive_strength: 23800111.71 Pa
  tensile_strength: 1876972.16 Pa
  strain_at_peak: 0.0009188126007
  fracture_energy: 130.534812 J/m2
  fracture_energy_std: 2.7316071 J/m2
  youngs_modulus_std: 532245894.6 Pa
  poisson_ratio_std: 0.01327188918
  compressive_strength_std: 1104584.09 Pa
  tensile_strength_std: 87013.07642 Pa
  strain_at_peak_std: 8.811175218e-05
  tensile_modulus: 2.609425601e+10 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 14
  fit_evaluations: 1
  simulations: 123
  threads: 2
  wall_time: 250.4041967 s
  objective: 0.0002877993357
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 8.119758466, high: 16.11798677}
  rate_change_compression: 0.01666955196
  rate_change_tension: 0.002339258816
  note: ""
curves:
  - "c16.curves.csv"
  - "c16.curves.h5"
