# A material.yaml for the scenario fuzzer's seeds (format of docs/input-format.md, "material.yaml").
material: "fuzz C30"
micro:
  density: 2400 kg/m3
  packing_fraction: 0.85
  kn_contact: 1.6e9 N/m
  ks_contact: 0.6e9 N/m
  kn_pore: 1.6e9 N/m
  ks_pore: 0.6e9 N/m
  alpha: 1.05
  beta: 1.0004
  cohesion: 800 N
  pore_friction: 0.5
  contact_friction: 0.5
  dashpot_ratio: 0.05
calibrated_at:
  thickness: 0.1 m
  mean_diameter: 7.5 mm
  min_diameter: 5 mm
  max_diameter: 10 mm
  packing: random
target: {youngs_modulus: 30 GPa, poisson_ratio: 0.2, compressive_strength: 30 MPa, tensile_strength: 3 MPa}
