name: block, body motion from a single-column file
structure: {template: block, nx: 4, nz: 4, diameter: 20 mm, support: none}
materials: {concrete: ../../fuzz/seeds/material/fuzz-c30.material.yaml}
load:
  ground_motion: {apply: body, kind: record, file: ../../fuzz/seeds/text/single-column.txt, format: single, dt: 0.01 s, unit: gal}
duration: 0.1 s
