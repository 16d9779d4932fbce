# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "C50/60"
micro:
  density: 2400 kg/m3
  packing_fraction: 0.8216539605
  kn_contact: 552329609.1 N/m
  ks_contact: 202195209.2 N/m
  kn_pore: 2209318436 N/m
  ks_pore: 808780836.6 N/m
  alpha: 1.5
  beta: 1.000099461
  cohesion: 11135.06913 N
  softening_opening: 1.56629211e-05 m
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
  vp: 4007.37168 m/s
  vs: 2534.484388 m/s
  bond_density: 3.531553132
  pore_share: 0.8
  shear_ratio: 0.3660770776
  stiffness_scale: 1.054368303
  strain_limit: 9.946087073e-05
  cohesion_ratio: 6.798436895
  crack_factor: 0.3316700602
target:
  youngs_modulus: 3.7e+10 Pa
  poisson_ratio: 0.2
  compressive_strength: 58000000 Pa
  tensile_strength: 4071626.425 Pa
  strain_at_peak: 0.00245
  fracture_energy: 151.6142071 J/m2
measured:
  youngs_modulus: 3.700205283e+10 Pa
  poisson_ratio: 0.2653101268
  compressive_strength: 58417472.6 Pa
  tensile_strength: 4111127.834 Pa
  strain_at_peak: 0.00177607951
  fracture_energy: 153.8207496 J/m2
  fracture_energy_std: 25.52337696 J/m2
  youngs_modulus_std: 698158708.8 Pa
  poisson_ratio_std: 0.01695309158
  compressive_strength_std: 3875314.096 Pa
  tensile_strength_std: 269177.8107 Pa
  strain_at_peak_std: 0.0001164296022
  tensile_modulus: 3.343053712e+10 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 13
  fit_evaluations: 5
  simulations: 117
  threads: 2
  wall_time: 97.89412437 s
  objective: 0.0001446544351
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 5.940717566, high: 18.25575525}
  rate_change_compression: 0.001584069232
  rate_change_tension: 0.002238807108
  note: ""
curves:
  - "c50.curves.csv"
  - "c50.curves.h5"
