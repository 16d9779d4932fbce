# C30/37 concrete (materials/c30.mix.yaml) calibrated on a triangular lattice of 50 mm discs, for
# the members of scenarios/paper/ (Figs. 5, 8, 9, 10) and the demo that are built as lattices:
#   mdem calibrate materials/c30-triangular.mix.yaml -o materials/c30-triangular.material.yaml
# The virtual specimen keeps c30's size in disc diameters (100 mm x 200 mm at a 7.5 mm mean:
# 13.3 x 26.7 diameters). A lattice does not depend on the seed, so one seed is exact.
mix: C30/37 (triangular lattice)
youngs_modulus: 33 GPa
poisson_ratio: 0.2
density: 2400 kg/m3
compressive_strength: 30 MPa
tensile_strength: 2.9 MPa
strain_at_peak: 2.2 ‰
gravel: {packing: triangular, diameter: 50 mm}
specimen: {width: 667 mm, height: 1333 mm, thickness: 100 mm}
seeds: [1]
