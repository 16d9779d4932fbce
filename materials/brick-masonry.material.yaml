# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "brick masonry"
micro:
  density: 1800 kg/m3
  packing_fraction: 0.8198958442
  kn_contact: 82744253.06 N/m
  ks_contact: 43297743.7 N/m
  kn_pore: 330977012.2 N/m
  ks_pore: 173190974.8 N/m
  alpha: 1.5
  beta: 1.000129876
  cohesion: 1963.081179 N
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
  vp: 1846.634689 m/s
  vs: 1203.858531 m/s
  bond_density: 3.556503845
  pore_share: 0.8
  shear_ratio: 0.5232719143
  stiffness_scale: 1.042242567
  strain_limit: 0.0001298759855
  cohesion_ratio: 6.118544261
target:
  youngs_modulus: 6000000000 Pa
  poisson_ratio: 0.15
  compressive_strength: 8000000 Pa
  tensile_strength: 500000 Pa
measured:
  youngs_modulus: 5995318738 Pa
  poisson_ratio: 0.1674589229
  compressive_strength: 8117131.636 Pa
  tensile_strength: 493375.6468 Pa
  strain_at_peak: 0.001544314316
  youngs_modulus_std: 90544290.4 Pa
  poisson_ratio_std: 0.0186727882
  compressive_strength_std: 1373247.996 Pa
  tensile_strength_std: 18633.02459 Pa
  strain_at_peak_std: 0.0002876026524
  tensile_modulus: 5348762436 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 10
  fit_evaluations: 8
  simulations: 126
  threads: 2
  wall_time: 134.2130219 s
  objective: 0.0003891573711
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 4.519538568, high: 20.61151374}
  rate_change_compression: 0.03035327889
  rate_change_tension: 0.0007662639198
  note: "halving the loading rate changed the mean peak by 3.0% (more than 2%): the seeds' crack paths branched; more seeds narrow it"
curves:
  - "brick-masonry.curves.csv"
  - "brick-masonry.curves.h5"
