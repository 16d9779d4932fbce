structure: {template: specimen, packing: {kind: triangular, diameter: 0.0001 mm}}
materials: {concrete: {file: ../../fuzz/seeds/material/fuzz-c30.material.yaml}}
load: {gravity: off}
duration: 1 ms
