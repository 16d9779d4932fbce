# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "C50/60"
micro:
  density: 2400 kg/m3
  packing_fraction: 0.8198958442
  kn_contact: 558907212.7 N/m
  ks_contact: 208286456.5 N/m
  kn_pore: 2235628851 N/m
  ks_pore: 833145826.1 N/m
  alpha: 1.5
  beta: 1.000168594
  cohesion: 17492.50247 N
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
  vp: 4007.37168 m/s
  vs: 2534.484388 m/s
  bond_density: 3.556503845
  pore_share: 0.8
  shear_ratio: 0.3726673262
  stiffness_scale: 1.074462514
  strain_limit: 0.0001685936311
  cohesion_ratio: 6.217955478
target:
  youngs_modulus: 3.7e+10 Pa
  poisson_ratio: 0.2
  compressive_strength: 58000000 Pa
  tensile_strength: 4071626.425 Pa
  strain_at_peak: 0.00245
measured:
  youngs_modulus: 3.722323332e+10 Pa
  poisson_ratio: 0.2819750168
  compressive_strength: 57333231.43 Pa
  tensile_strength: 3958560.364 Pa
  strain_at_peak: 0.00179145789
  youngs_modulus_std: 791567882.1 Pa
  poisson_ratio_std: 0.05902489463
  compressive_strength_std: 8207023.973 Pa
  tensile_strength_std: 204298.9034 Pa
  strain_at_peak_std: 0.0002206069302
  tensile_modulus: 3.395655549e+10 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 13
  fit_evaluations: 11
  simulations: 155
  threads: 2
  wall_time: 194.4483381 s
  objective: 0.0009267985952
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 4.868808115, high: 18.99634853}
  rate_change_compression: 0.008477706083
  rate_change_tension: 0.002078991968
  note: ""
curves:
  - "c50.curves.csv"
  - "c50.curves.h5"
