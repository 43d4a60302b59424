# Series RLC circuit switched onto a 10 V battery at t = 0 (analytic: underdamped step).
bondgraph: rlc_step
parameters: {R: 1.0, L: 2.0e-3, C: 1.0e-3, U0: 10}
elements:
  U:  {type: Se, e: U0}
  J:  {type: "1"}
  R1: {type: R, r: R}
  L1: {type: I, i: L, p0: 0}
  C1: {type: C, c: C, q0: 0}
bonds:
  - [U, J]
  - [J, R1]
  - {from: J, to: L1, name: bL}
  - [J, C1]
outputs: [f(L1), q(C1), e(C1)]
