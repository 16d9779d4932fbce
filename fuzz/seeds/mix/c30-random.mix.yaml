mix: C30/37
youngs_modulus: 33 GPa
poisson_ratio: 0.2
density: 2400 kg/m3
compressive_strength: 38 MPa
tensile_strength: 2.9 MPa
strain_at_peak: 2.2 ‰
gravel: {min_diameter: 5 mm, max_diameter: 10 mm}
specimen: {width: 100 mm, height: 200 mm, thickness: 100 mm}
seeds: 3
plane: plane_stress
model: {bonding_range: 1.05, pore_share: 0.5, pore_friction: 0.5, contact_friction: 0.5, dashpot_ratio: 0.05, shear_ratio: 0.4}
priority: both
