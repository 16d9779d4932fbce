# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "C30/37 (triangular lattice)"
micro:
  density: 2400 kg/m3
  packing_fraction: 0.9076835868
  kn_contact: 532699502.9 N/m
  ks_contact: 289949475.9 N/m
  kn_pore: 2130798012 N/m
  ks_pore: 1159797904 N/m
  alpha: 1.5
  beta: 1.000084634
  cohesion: 13799.18307 N
  softening_opening: 2.2198677e-06 m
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
  stiffness_scale: 1.015147837
  strain_limit: 8.46344111e-05
  cohesion_ratio: 1.530361786
  crack_factor: 0.03433106778
target:
  youngs_modulus: 3.3e+10 Pa
  poisson_ratio: 0.2
  compressive_strength: 30000000 Pa
  tensile_strength: 2900000 Pa
  strain_at_peak: 0.0022
  fracture_energy: 134.6494817 J/m2
measured:
  youngs_modulus: 3.290083612e+10 Pa
  poisson_ratio: 0.6691489592
  compressive_strength: 30190249.02 Pa
  tensile_strength: 2883506.709 Pa
  strain_at_peak: 0.000914243846
  fracture_energy: 181.8900078 J/m2
  fracture_energy_std: 0 J/m2
  youngs_modulus_std: 0 Pa
  poisson_ratio_std: 0
  compressive_strength_std: 0 Pa
  tensile_strength_std: 0 Pa
  strain_at_peak_std: 0
  tensile_modulus: 2.898436125e+10 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 8
  fit_evaluations: 1
  simulations: 37
  threads: 2
  wall_time: 17.31348072 s
  objective: 7.249354066e-05
  reached: no
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 6.727570588, high: 70.23307112}
  rate_change_compression: 0.0004798987803
  rate_change_tension: 0.003728865729
  note: "G_f 181.9 J/m2 (+35.1%) is outside its tolerance"
curves:
  - "c30-triangular.curves.csv"
  - "c30-triangular.curves.h5"
