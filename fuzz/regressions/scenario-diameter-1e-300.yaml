structure: {template: specimen, packing: {kind: triangular, diameter: 1e-300 m}}
materials: {concrete: {file: ../../fuzz/seeds/material/fuzz-c30.material.yaml}}
load: {gravity: off}
duration: 1 ms
