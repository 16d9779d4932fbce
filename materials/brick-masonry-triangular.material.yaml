# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "brick masonry (triangular lattice)"
micro:
  density: 1800 kg/m3
  packing_fraction: 0.9073344651
  kn_contact: 102574178.4 N/m
  ks_contact: 46751409.42 N/m
  kn_pore: 410296713.5 N/m
  ks_pore: 187005637.7 N/m
  alpha: 1.5
  beta: 1.000062162
  cohesion: 4366.504894 N
  softening_opening: 6.256535259e-05 m
  pore_friction: 0.5
  contact_friction: 0.5
  dashpot_ratio: 0.5
calibrated_at:
  thickness: 0.1 m
  mean_diameter: 0.06 m
  min_diameter: 0.06 m
  max_diameter: 0.06 m
  packing: triangular
  plane: plane_stress
  specimen: {width: 0.78 m, height: 1.56 m}
  seeds: [1]
derivation:
  vp: 1846.634689 m/s
  vs: 1203.858531 m/s
  bond_density: 3.122727273
  pore_share: 0.8
  shear_ratio: 0.4557814663
  stiffness_scale: 1.134435444
  strain_limit: 6.216162711e-05
  cohesion_ratio: 2.853397582
  crack_factor: 0.2225939237
target:
  youngs_modulus: 6000000000 Pa
  poisson_ratio: 0.15
  compressive_strength: 8000000 Pa
  tensile_strength: 500000 Pa
  fracture_energy: 106.1399938 J/m2
measured:
  youngs_modulus: 5999308984 Pa
  poisson_ratio: 0.6939096728
  compressive_strength: 7819257.863 Pa
  tensile_strength: 510750.806 Pa
  strain_at_peak: 0.001296877032
  fracture_energy: 114.8480519 J/m2
  fracture_energy_std: 0 J/m2
  youngs_modulus_std: 0 Pa
  poisson_ratio_std: 0
  compressive_strength_std: 0 Pa
  tensile_strength_std: 0 Pa
  strain_at_peak_std: 0
  tensile_modulus: 5541530747 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 11
  fit_evaluations: 9
  simulations: 42
  threads: 2
  wall_time: 24.47623307 s
  objective: 0.000974779942
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 6.789920779, high: 69.50332369}
  rate_change_compression: 0.002489164165
  rate_change_tension: 0.0006394674415
  note: ""
curves:
  - "brick-masonry-triangular.curves.csv"
  - "brick-masonry-triangular.curves.h5"
