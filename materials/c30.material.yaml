# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "C30/37"
micro:
  density: 2400 kg/m3
  packing_fraction: 0.8216539605
  kn_contact: 499107570.5 N/m
  ks_contact: 166369190.2 N/m
  kn_pore: 1996430282 N/m
  ks_pore: 665476760.7 N/m
  alpha: 1.5
  beta: 1.000064528
  cohesion: 5095.303927 N
  softening_opening: 2.184729113e-05 m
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
  stiffness_scale: 1.068257517
  strain_limit: 6.452804554e-05
  cohesion_ratio: 5.306328848
  crack_factor: 0.3759066497
target:
  youngs_modulus: 3.3e+10 Pa
  poisson_ratio: 0.2
  compressive_strength: 30000000 Pa
  tensile_strength: 2900000 Pa
  strain_at_peak: 0.0022
  fracture_energy: 134.6494817 J/m2
measured:
  youngs_modulus: 3.301928022e+10 Pa
  poisson_ratio: 0.2669710084
  compressive_strength: 30427298.66 Pa
  tensile_strength: 2888517.303 Pa
  strain_at_peak: 0.001032961586
  fracture_energy: 139.9831642 J/m2
  fracture_energy_std: 18.5581064 J/m2
  youngs_modulus_std: 591795580.1 Pa
  poisson_ratio_std: 0.01593947537
  compressive_strength_std: 2418568.051 Pa
  tensile_strength_std: 180960.6771 Pa
  strain_at_peak_std: 6.852760467e-05
  tensile_modulus: 2.98261284e+10 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 25
  fit_evaluations: 23
  simulations: 174
  threads: 2
  wall_time: 146.0543839 s
  objective: 0.0002157593047
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 6.598804132, high: 17.41755607}
  rate_change_compression: 0.0008083688461
  rate_change_tension: 0.001547526886
  note: ""
curves:
  - "c30.curves.csv"
  - "c30.curves.h5"
