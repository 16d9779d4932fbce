# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "C30/37 (triangular lattice)"
micro:
  density: 2400 kg/m3
  packing_fraction: 0.9076835868
  kn_contact: 536363120.1 N/m
  ks_contact: 291943590.6 N/m
  kn_pore: 2145452480 N/m
  ks_pore: 1167774362 N/m
  alpha: 1.5
  beta: 1.00008407
  cohesion: 13878.16023 N
  pore_friction: 0.5
  contact_friction: 0.5
  dashpot_ratio: 0.5
calibrated_at:
  thickness: 0.1 m
  mean_diameter: 0.05 m
  min_diameter: 0.05 m
  max_diameter: 0.05 m
  packing: triangular
  plane: plane_stress
  specimen: {width: 0.667 m, height: 1.333 m}
  seeds: [1]
derivation:
  vp: 3784.562943 m/s
  vs: 2393.567769 m/s
  bond_density: 3.144350468
  pore_share: 0.8
  shear_ratio: 0.5443021334
  stiffness_scale: 1.022129471
  strain_limit: 8.407006936e-05
  cohesion_ratio: 1.538868775
target:
  youngs_modulus: 3.3e+10 Pa
  poisson_ratio: 0.2
  compressive_strength: 30000000 Pa
  tensile_strength: 2900000 Pa
  strain_at_peak: 0.0022
measured:
  youngs_modulus: 3.314109264e+10 Pa
  poisson_ratio: 0.6484059783
  compressive_strength: 30548852.72 Pa
  tensile_strength: 2884631.593 Pa
  strain_at_peak: 0.0009185041018
  youngs_modulus_std: 0 Pa
  poisson_ratio_std: 0
  compressive_strength_std: 0 Pa
  tensile_strength_std: 0 Pa
  strain_at_peak_std: 0
  tensile_modulus: 2.918353003e+10 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 8
  fit_evaluations: 6
  simulations: 24
  threads: 1
  wall_time: 46.70851443 s
  objective: 0.0003569215393
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 4.395535777, high: 70.48490618}
  rate_change_compression: 0.0009146100485
  rate_change_tension: 0.00323876983
  note: ""
curves:
  - "c30-triangular.curves.csv"
  - "c30-triangular.curves.h5"
