structure: {template: block, nx: 1000000000, nz: 1000000, diameter: 20 mm}
materials: {concrete: {file: ../../fuzz/seeds/material/fuzz-c30.material.yaml}}
load: {gravity: off}
duration: 1 ms
