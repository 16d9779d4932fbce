# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "C16/20"
micro:
  density: 2400 kg/m3
  packing_fraction: 0.8216539605
  kn_contact: 671328184.9 N/m
  ks_contact: 245729766.2 N/m
  kn_pore: 2685312739 N/m
  ks_pore: 982919064.7 N/m
  alpha: 1.5
  beta: 1.000024025
  cohesion: 8672.127147 N
  softening_opening: 2.890073381e-05 m
  compression_peak_strain: 0.0001488651307
  compression_shape: 1.05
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
  stiffness_scale: 1.657923884
  strain_limit: 2.402538397e-05
  cohesion_ratio: 18.03379606
  crack_factor: 0.5277079377
target:
  youngs_modulus: 2.86e+10 Pa
  poisson_ratio: 0.2
  compressive_strength: 24000000 Pa
  tensile_strength: 1904881.262 Pa
  strain_at_peak: 0.00187
  fracture_energy: 129.3483472 J/m2
measured:
  youngs_modulus: 2.858610891e+10 Pa
  poisson_ratio: 0.2495155455
  compressive_strength: 23381229.86 Pa
  tensile_strength: 1956393.583 Pa
  strain_at_peak: 0.001847005454
  fracture_energy: 127.2076197 J/m2
  fracture_energy_std: 4.122173969 J/m2
  youngs_modulus_std: 2503409533 Pa
  poisson_ratio_std: 0.01480551064
  compressive_strength_std: 672353.1258 Pa
  tensile_strength_std: 81073.94923 Pa
  strain_at_peak_std: 0.000144318946
  tensile_modulus: 4.052062642e+10 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 21
  fit_evaluations: 1
  simulations: 177
  threads: 1
  wall_time: 752.8092374 s
  objective: 0.001394256068
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 8.119758466, high: 16.11798677}
  rate_change_compression: 0.0004218377732
  rate_change_tension: 0.003171909342
  note: ""
curves:
  - "c16.curves.csv"
  - "c16.curves.h5"
