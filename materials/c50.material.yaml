# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "C50/60"
micro:
  density: 2400 kg/m3
  packing_fraction: 0.8216539605
  kn_contact: 564098103 N/m
  ks_contact: 188032701 N/m
  kn_pore: 2256392412 N/m
  ks_pore: 752130804 N/m
  alpha: 1.5
  beta: 1.00009818
  cohesion: 11662.69104 N
  softening_opening: 1.581543512e-05 m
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
  shear_ratio: 0.3333333333
  stiffness_scale: 1.076833742
  strain_limit: 9.818002075e-05
  cohesion_ratio: 7.062976272
  crack_factor: 0.3420353301
target:
  youngs_modulus: 3.7e+10 Pa
  poisson_ratio: 0.2
  compressive_strength: 58000000 Pa
  tensile_strength: 4071626.425 Pa
  strain_at_peak: 0.00245
  fracture_energy: 151.6142071 J/m2
measured:
  youngs_modulus: 3.708616233e+10 Pa
  poisson_ratio: 0.2915155969
  compressive_strength: 56903693.61 Pa
  tensile_strength: 4080696.917 Pa
  strain_at_peak: 0.001731893707
  fracture_energy: 159.2096336 J/m2
  fracture_energy_std: 23.84139612 J/m2
  youngs_modulus_std: 648434872.6 Pa
  poisson_ratio_std: 0.02406005896
  compressive_strength_std: 4769998.499 Pa
  tensile_strength_std: 278927.2027 Pa
  strain_at_peak_std: 0.0001322393967
  tensile_modulus: 3.370957553e+10 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 13
  fit_evaluations: 5
  simulations: 114
  threads: 2
  wall_time: 96.20078622 s
  objective: 0.0003691033871
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 5.804892035, high: 17.94747136}
  rate_change_compression: 0.003614799634
  rate_change_tension: 0.00178816401
  note: ""
curves:
  - "c50.curves.csv"
  - "c50.curves.h5"
