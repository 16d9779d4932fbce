# Reinforcing steel B500 (EN 1992-1-1 §3.2): E = 200 GPa, f_y = 500 MPa. Tension only: the bars'
# pore-springs are calibrated to break at the yield strength in a virtual tension test (the model
# has no plasticity, so "yield" is where a bar's springs crack). The paper used E_steel = 15·E_c;
# a scenario can ask for that with {file: steel.material.yaml, stiffness_scale: k}.
mix: B500 reinforcing steel
youngs_modulus: 200 GPa
poisson_ratio: 0.3
density: 7850 kg/m3
yield_strength: 500 MPa
gravel: {min_diameter: 5 mm, max_diameter: 10 mm}
specimen: {width: 100 mm, height: 200 mm, thickness: 100 mm}
seeds: [1, 2, 3, 4, 5]
