# Two capacitors in parallel behind a resistor, both fixed in derivative causality: one loop
# (two class-3 ZCPs) opened at the effort of R1's bond, a differential break variable that is
# not an energy variable. Its start value is solved so that q(K1) = q10 and q(K2) = q20 (they
# must agree: q10/C1 = q20/C2). With U constant and e0 = q10/C1:
#   e(J0) = U - (U - e0) exp(-t / (R (C1 + C2))).
bondgraph: rc_two_caps
parameters: {U: 10, R: 1.0, C1: 1.0, C2: 1.0, q10: 0, q20: 0}
elements:
  U0: {type: Se, e: U}
  J1: {type: "1"}
  R1: {type: R, r: R}
  J0: {type: "0"}
  K1: {type: C, c: C1, q0: q10, causality: derivative}
  K2: {type: C, c: C2, q0: q20, causality: derivative}
bonds:
  - [U0, J1]
  - [J1, R1]
  - [J1, J0]
  - [J0, K1]
  - [J0, K2]
outputs: [e(J0), q(K1), q(K2), f(R1)]
