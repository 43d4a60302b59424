# Two equal capacitors in series on a voltage source: one in integral, one in derivative
# causality, a ZCP (class 1) between them; each carries half the source voltage.
bondgraph: caps_series
parameters: {C: 1.0e-3, U0: 10, w: 50}
elements:
  U:  {type: Se, e: "U0*sin(w*t)"}
  J:  {type: "1"}
  Ca: {type: C, c: C, q0: 0}
  Cb: {type: C, c: C, q0: 0}
bonds:
  - [U, J]
  - [J, Ca]
  - [J, Cb]
outputs: [e(U), e(Ca), e(Cb), f(J)]
