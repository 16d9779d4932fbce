structure: {template: block, nx: 2, nz: 2, diameter: 20 mm}
materials: {concrete: {file: ../../fuzz/seeds/material/fuzz-c30.material.yaml}}
load: {ground_motion: {apply: support, kind: sine, amplitude: 1 g, period: 1 s, cycles: 1e300}}
duration: 1 ms
