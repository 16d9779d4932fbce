# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "C30/37"
micro:
  density: 2400 kg/m3
  packing_fraction: 0.8216539605
  kn_contact: 498877522 N/m
  ks_contact: 166292507.3 N/m
  kn_pore: 1995510088 N/m
  ks_pore: 665170029.3 N/m
  alpha: 1.5
  beta: 1.000064302
  cohesion: 5082.403706 N
  softening_opening: 2.192731222e-05 m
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
  shear_ratio: 0.3333333333
  stiffness_scale: 1.067765136
  strain_limit: 6.430242424e-05
  cohesion_ratio: 5.313915102
  crack_factor: 0.2019082983
target:
  youngs_modulus: 3.3e+10 Pa
  poisson_ratio: 0.2
  compressive_strength: 30000000 Pa
  tensile_strength: 2900000 Pa
  strain_at_peak: 0.0022
  fracture_energy: 134.6494817 J/m2
measured:
  youngs_modulus: 3.300130406e+10 Pa
  poisson_ratio: 0.267317851
  compressive_strength: 30371497.38 Pa
  tensile_strength: 2883576.2 Pa
  strain_at_peak: 0.001031384881
  fracture_energy: 140.2581274 J/m2
  fracture_energy_std: 18.5252828 J/m2
  youngs_modulus_std: 591753023.9 Pa
  poisson_ratio_std: 0.01593611665
  compressive_strength_std: 2399312.864 Pa
  tensile_strength_std: 181095.6299 Pa
  strain_at_peak_std: 6.854455061e-05
  tensile_modulus: 2.981237308e+10 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 25
  fit_evaluations: 9
  simulations: 183
  threads: 2
  wall_time: 324.8267474 s
  objective: 0.0001837236516
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 6.598780465, high: 17.42508734}
  rate_change_compression: 0.0005365236841
  rate_change_tension: 0.001592596249
  note: ""
curves:
  - "c30.curves.csv"
  - "c30.curves.h5"
