# The scanner with the aircraft welded to the ground (the servo-step scenes): scanner.yaml
# included whole, its aircraft inertia fields I_B and I_9 replaced by zero flow sources and its
# Euler junction GY_B left out. Same parameters, callbacks, discrete variables and output
# columns as scanner.yaml (the aircraft's controls and weight have nothing to act on).
# Analysis and checks: docs/bondgraph-scanner.md, tests/bg/bg_scanner.c.
bondgraph: scanner_fixed
elements:
  FIX_W: {type: Sf, f: [0, 0, 0]}     # omega_B = 0
  FIX_V: {type: Sf, f: [0, 0, 0]}     # v_B = 0
include:
  - {file: scanner.yaml, prefix: "", replace: {I_B: FIX_W, I_9: FIX_V, GY_B: ~}, outputs: true}
bonds: []
