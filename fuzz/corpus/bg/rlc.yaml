# Series RLC circuit on a 50 Hz voltage source (the scalar core of the format).
bondgraph: rlc
parameters: {R: 1.0, L: 2.0e-3, C: 1.0e-3}
elements:
  U:  {type: Se, e: "10*sin(2*pi*50*t)"}   # V
  J:  {type: "1"}                          # common current
  R1: {type: R, r: R}                      # e = r f
  L1: {type: I, i: L, p0: 0}               # f = p / i, state p (flux linkage, V s)
  C1: {type: C, c: C, q0: 0}               # e = q / c, state q (charge, C)
bonds:                                     # [from, to]: the half-arrow points from -> to
  - [U, J]
  - [J, R1]
  - {from: J, to: L1, name: bL}
  - [J, C1]
outputs: [e(R1), f(L1), q(C1), p(L1)]
