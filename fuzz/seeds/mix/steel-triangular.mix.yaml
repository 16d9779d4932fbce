mix: rebar steel
youngs_modulus: 200 GPa
poisson_ratio: 0.24
density: 7850 kg/m3
yield_strength: 500 MPa
gravel: {packing: triangular, diameter: 10 mm}
plane: plane_strain
seeds: 1
priority: tensile
