structure: {template: block, nx: 4611686018427387904, nz: 3, diameter: 20 mm}
materials: {concrete: {file: ../../fuzz/seeds/material/fuzz-c30.material.yaml}}
load: {gravity: off}
duration: 1 ms
