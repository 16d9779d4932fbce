# mdem material: micro-parameters for `mdem run` (docs/input-format.md, "material.yaml";
# derivation in docs/calibration.md). SI units.
material: "C50/60"
micro:
  density: 2400 kg/m3
  packing_fraction: 0.8216539605
  kn_contact: 555580882.1 N/m
  ks_contact: 203385425.7 N/m
  kn_pore: 2222323528 N/m
  ks_pore: 813541702.8 N/m
  alpha: 1.5
  beta: 1.000097016
  cohesion: 16081.96187 N
  softening_opening: 1.55712613e-05 m
  compression_peak_strain: 0.001141946187
  compression_shape: 1.05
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
  shear_ratio: 0.3660770776
  stiffness_scale: 1.060574813
  strain_limit: 9.701557422e-05
  cohesion_ratio: 10.00730213
  crack_factor: 0.3316700602
target:
  youngs_modulus: 3.7e+10 Pa
  poisson_ratio: 0.2
  compressive_strength: 58000000 Pa
  tensile_strength: 4071626.425 Pa
  strain_at_peak: 0.00245
  fracture_energy: 151.6142071 J/m2
measured:
  youngs_modulus: 3.716955425e+10 Pa
  poisson_ratio: 0.2630227584
  compressive_strength: 57069313.82 Pa
  tensile_strength: 4059342.289 Pa
  strain_at_peak: 0.002308709215
  fracture_energy: 165.8846503 J/m2
  fracture_energy_std: 25.84143064 J/m2
  youngs_modulus_std: 721825932.5 Pa
  poisson_ratio_std: 0.008294334717
  compressive_strength_std: 1974303.709 Pa
  tensile_strength_std: 255650.1199 Pa
  strain_at_peak_std: 0.0001596638851
  tensile_modulus: 3.362736561e+10 Pa
fit:
  algorithm: "LN_BOBYQA"
  evaluations: 17
  fit_evaluations: 5
  simulations: 144
  threads: 1
  wall_time: 519.0948791 s
  objective: 0.0002708074054
  reached: yes
  strength_tolerance: 0.03
  modulus_tolerance: 0.05
  reachable_ratio: {low: 5.940717566, high: 18.25575525}
  rate_change_compression: 0.001162855878
  rate_change_tension: 0.002161762432
  note: ""
curves:
  - "c50.curves.csv"
  - "c50.curves.h5"
