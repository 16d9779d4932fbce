structure: {template: rc_pier, width: 1e300 m, packing: {kind: triangular, diameter: 50 mm}}
materials: {concrete: {file: ../../fuzz/seeds/material/fuzz-c30.material.yaml}}
load: {gravity: off}
duration: 1 ms
