# Brick masonry (materials/brick-masonry.mix.yaml) calibrated on a triangular lattice of 60 mm
# discs, for the walls of scenarios/paper/ Figs. 6 and 8 (paper model 1):
#   mdem calibrate materials/brick-masonry-triangular.mix.yaml -o materials/brick-masonry-triangular.material.yaml
# The virtual specimen is 13 x 26 disc diameters (brick-masonry's is 13.3 x 26.7: at 800 mm x
# 1600 mm the final compression test of this lattice stopped at its first sample, a transient
# the calibrator took for the peak). A lattice does not depend on the seed, so one seed is exact.
mix: brick masonry (triangular lattice)
youngs_modulus: 6 GPa
poisson_ratio: 0.15
density: 1800 kg/m3
compressive_strength: 8 MPa
tensile_strength: 0.5 MPa
strain_at_peak: none        # no ε_c1 target: EC2's is concrete's
gravel: {packing: triangular, diameter: 60 mm}
specimen: {width: 780 mm, height: 1560 mm, thickness: 100 mm}
seeds: [1]
