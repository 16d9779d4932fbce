# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "brick masonry"
micro:
  density: 1800 kg/m3
  packing_fraction: 0.8216539605
  kn_contact: 83801698.95 N/m
  ks_contact: 43137199.48 N/m
  kn_pore: 335206795.8 N/m
  ks_pore: 172548797.9 N/m
  alpha: 1.5
  beta: 1.000043092
  cohesion: 1509.410825 N
  softening_opening: 0.0001032359818 m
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
  vp: 1846.634689 m/s
  vs: 1203.858531 m/s
  bond_density: 3.531553132
  pore_share: 0.8
  shear_ratio: 0.5147532809
  stiffness_scale: 1.04815679
  strain_limit: 4.309235008e-05
  cohesion_ratio: 14.01913419
  crack_factor: 0.358783527
target:
  youngs_modulus: 6000000000 Pa
  poisson_ratio: 0.15
  compressive_strength: 8000000 Pa
  tensile_strength: 500000 Pa
  fracture_energy: 106.1399938 J/m2
measured:
  youngs_modulus: 5999978713 Pa
  poisson_ratio: 0.2234578414
  compressive_strength: 7998190.881 Pa
  tensile_strength: 501068.3137 Pa
  strain_at_peak: 0.001435041935
  fracture_energy: 112.0216361 J/m2
  fracture_energy_std: 15.62764202 J/m2
  youngs_modulus_std: 127755584.6 Pa
  poisson_ratio_std: 0.004180408654
  compressive_strength_std: 193132.2828 Pa
  tensile_strength_std: 24356.01092 Pa
  strain_at_peak_std: 8.490068062e-05
  tensile_modulus: 5310666719 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 13
  fit_evaluations: 5
  simulations: 157
  threads: 2
  wall_time: 738.177926 s
  objective: 4.606592642e-06
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 11.90860816, high: 99.94625543}
  rate_change_compression: 0.001436136383
  rate_change_tension: 0.005909153718
  note: ""
curves:
  - "brick-masonry.curves.csv"
  - "brick-masonry.curves.h5"
