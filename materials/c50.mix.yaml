# C50/60 concrete (EN 1992-1-1 table 3.1): f_cm = 58 MPa, E_cm = 22·(f_cm/10)^0.3 = 37 GPa,
# ε_c1 = 2.45 ‰. No tensile_strength: the Eurocode 2 default f_ctm = 0.30·(f_cm − 8 MPa)^(2/3)
# = 4.07 MPa is used (the largest class it holds for).
mix: C50/60
youngs_modulus: 37 GPa
poisson_ratio: 0.2
density: 2400 kg/m3
compressive_strength: 58 MPa
strain_at_peak: 2.45 ‰
gravel: {min_diameter: 5 mm, max_diameter: 10 mm}
specimen: {width: 100 mm, height: 200 mm, thickness: 100 mm}
seeds: [1, 2, 3]
