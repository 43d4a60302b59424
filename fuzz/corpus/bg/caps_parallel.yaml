# Two capacitors in parallel on a voltage source: both in derivative causality, no state.
# The source current is (C1 + C2) dU/dt.
bondgraph: caps_parallel
parameters: {C1: 1.0e-3, C2: 2.5e-3, U0: 5, w: 100}
elements:
  U:  {type: Se, e: "U0*sin(w*t)"}
  N:  {type: "0"}
  Ca: {type: C, c: C1}
  Cb: {type: C, c: C2}
bonds:
  - [U, N]
  - [N, Ca]
  - [N, Cb]
outputs: [f(U), e(Ca), f(Ca), f(Cb)]
