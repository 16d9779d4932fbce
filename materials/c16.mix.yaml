# C16/20 concrete (EN 1992-1-1 table 3.1), the weak mix: f_cm = 24 MPa, E_cm = 22·(f_cm/10)^0.3
# = 28.6 GPa, ε_c1 = 0.7·f_cm^0.31 = 1.87 ‰. No tensile_strength: the Eurocode 2 default
# f_ctm = 0.30·(f_cm − 8 MPa)^(2/3) = 1.90 MPa; no fracture_energy: fib MC2010 73·f_cm^0.18.
mix: C16/20
youngs_modulus: 28.6 GPa
poisson_ratio: 0.2
density: 2400 kg/m3
compressive_strength: 24 MPa
strain_at_peak: 1.87 ‰
gravel: {min_diameter: 5 mm, max_diameter: 10 mm}
specimen: {width: 100 mm, height: 200 mm, thickness: 100 mm}
seeds: [1, 2, 3]
