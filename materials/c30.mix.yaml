# C30/37 concrete (EN 1992-1-1 table 3.1), calibrated with `mdem calibrate materials/c30.mix.yaml
# -o materials/c30.material.yaml` (docs/calibration.md). What a user knows about the mix:
mix: C30/37
youngs_modulus: 33 GPa
poisson_ratio: 0.2
density: 2400 kg/m3
compressive_strength: 30 MPa
tensile_strength: 2.9 MPa          # optional: Eurocode 2 f_ctm if absent
strain_at_peak: 2.2 ‰              # EC2 ε_c1 (the default when absent: 0.7·f_cm^0.31 ‰); fitted only with --fit-strain-at-peak
# fracture_energy: optional, fib MC2010 73·f_cm^0.18 = 134.6 J/m2 if absent (fitted)
gravel: {min_diameter: 5 mm, max_diameter: 10 mm}
specimen: {width: 100 mm, height: 200 mm, thickness: 100 mm}
seeds: [1, 2, 3]
