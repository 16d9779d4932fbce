# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "brick masonry (triangular lattice)"
micro:
  density: 1800 kg/m3
  packing_fraction: 0.9073344651
  kn_contact: 99590902.48 N/m
  ks_contact: 45391687.56 N/m
  kn_pore: 398363609.9 N/m
  ks_pore: 181566750.2 N/m
  alpha: 1.5
  beta: 1.000080231
  cohesion: 3351.318392 N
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
  stiffness_scale: 1.10144143
  strain_limit: 8.023054491e-05
  cohesion_ratio: 1.747612082
target:
  youngs_modulus: 6000000000 Pa
  poisson_ratio: 0.15
  compressive_strength: 8000000 Pa
  tensile_strength: 500000 Pa
measured:
  youngs_modulus: 6000681769 Pa
  poisson_ratio: 0.8161069418
  compressive_strength: 7903946.389 Pa
  tensile_strength: 494646.3764 Pa
  strain_at_peak: 0.001318201604
  youngs_modulus_std: 0 Pa
  poisson_ratio_std: 0
  compressive_strength_std: 0 Pa
  tensile_strength_std: 0 Pa
  strain_at_peak_std: 0
  tensile_modulus: 5380154237 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 8
  fit_evaluations: 6
  simulations: 25
  threads: 1
  wall_time: 14.83215047 s
  objective: 0.0002617958782
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 9.078699995, high: 85.41999333}
  rate_change_compression: 0.001909913431
  rate_change_tension: 0.0002915899239
  note: ""
curves:
  - "brick-masonry-triangular.curves.csv"
  - "brick-masonry-triangular.curves.h5"
