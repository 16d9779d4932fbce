mix: C25 with a sieve curve
youngs_modulus: 31000 MPa
poisson_ratio: 0.2
density: 2.35 g/cm3
compressive_strength: 33 MPa
gravel:
  grading:
    - {diameter: 4 mm, passing: 0}
    - {diameter: 8 mm, passing: 40%}
    - {diameter: 16 mm, passing: 1}
specimen: {width: 150 mm, height: 300 mm}
seeds: [1, 2, 7]
priority: compressive
