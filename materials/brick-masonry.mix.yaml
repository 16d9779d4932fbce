# Solid clay brick masonry in cement–lime mortar, as a homogenised material (typical values:
# EN 1996-1-1 gives E ≈ 1000·f_k; flexural/tensile strength of a few tenths of a MPa). The
# discs stand for the bricks' aggregate-scale structure, not for whole bricks.
mix: brick masonry
youngs_modulus: 6 GPa
poisson_ratio: 0.15
density: 1800 kg/m3
compressive_strength: 8 MPa
tensile_strength: 0.5 MPa
strain_at_peak: none        # no ε_c1 target: EC2's is concrete's
gravel: {min_diameter: 5 mm, max_diameter: 10 mm}
specimen: {width: 100 mm, height: 200 mm, thickness: 100 mm}
seeds: [1, 2, 3]
