# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "C30/37"
micro:
  density: 2400 kg/m3
  packing_fraction: 0.8216539605
  kn_contact: 496374125.8 N/m
  ks_contact: 181692411.4 N/m
  kn_pore: 1985496503 N/m
  ks_pore: 726769645.7 N/m
  alpha: 1.5
  beta: 1.000064963
  cohesion: 9012.162995 N
  softening_opening: 1.840192041e-05 m
  compression_peak_strain: 0.0004361267996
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
  vp: 3784.562943 m/s
  vs: 2393.567769 m/s
  bond_density: 3.531553132
  pore_share: 0.8
  shear_ratio: 0.3660392474
  stiffness_scale: 1.062407029
  strain_limit: 6.496272735e-05
  cohesion_ratio: 9.373944722
  crack_factor: 0.3148912104
target:
  youngs_modulus: 3.3e+10 Pa
  poisson_ratio: 0.2
  compressive_strength: 30000000 Pa
  tensile_strength: 2900000 Pa
  strain_at_peak: 0.0022
  fracture_energy: 134.6494817 J/m2
measured:
  youngs_modulus: 3.300215484e+10 Pa
  poisson_ratio: 0.2412241928
  compressive_strength: 30856215.42 Pa
  tensile_strength: 2813991.772 Pa
  strain_at_peak: 0.002332505667
  fracture_energy: 134.0973166 J/m2
  fracture_energy_std: 7.264622267 J/m2
  youngs_modulus_std: 939546133.2 Pa
  poisson_ratio_std: 0.006266365773
  compressive_strength_std: 736570.0002 Pa
  tensile_strength_std: 148283.0259 Pa
  strain_at_peak_std: 0.0001545268296
  tensile_modulus: 3.004302377e+10 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 18
  fit_evaluations: 10
  simulations: 150
  threads: 1
  wall_time: 602.674882 s
  objective: 0.001698319319
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 6.632544918, high: 18.34247466}
  rate_change_compression: 0.002560375808
  rate_change_tension: 0.002867054325
  note: ""
curves:
  - "c30.curves.csv"
  - "c30.curves.h5"
